// harmonav::fuzzy: export of a Takagi-Sugeno system to other tools.
#pragma once

#include <string>
#include <vector>

#include "harmonav/fuzzy/ts_system.hpp"

namespace harmonav::fuzzy {

//! MATLAB Fuzzy Logic Toolbox .fis text: Type 'sugeno', AndMethod 'prod',
//! DefuzzMethod 'wtaver', one constant output MF per present rule. The input
//! gains are folded into the MF parameters, so the .fis takes raw (unscaled)
//! inputs; the output gain is folded into the constants. The outer MFs of a
//! triangular partition become trapmf shoulders so that inputs outside the
//! range saturate as they do here. Absent MFs and their rules are left out.
std::string to_fis(const TSSystem& system, const std::string& name = "harmonav",
                   const std::vector<std::string>& input_names = {}, const std::string& output_name = "u");

//! A self-contained C99 header defining `double <symbol>(const double *inputs)`
//! which returns u_c for raw inputs, with no dependency beyond <math.h> (only
//! included when a Gaussian or sigmoid MF needs exp). `symbol` must be a C identifier.
std::string to_c_header(const TSSystem& system, const std::string& symbol);

}  // namespace harmonav::fuzzy
