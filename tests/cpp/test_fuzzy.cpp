#include <gtest/gtest.h>
#include "harmonav/fuzzy/ts_system.hpp"
TEST(Smoke, Builds) { SUCCEED(); }
