# The C++ fuzz target of the readers, built by tools/run-sanitizers (clang, ASan, UBSan).
add_executable(fuzz_readers cpp/fuzz_readers.cpp)
target_link_libraries(fuzz_readers PRIVATE harmonav::core)
target_compile_options(fuzz_readers PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_readers PRIVATE -fsanitize=fuzzer)
