# libFuzzer harness of the case reader (-DHYGEAR_FUZZ=ON with clang++; doc/fuzzing.md).
# Builds only the reader's libraries and the harness; the seed corpus is the bundled cases.
add_executable(fuzz_case_reader fuzz_case_reader.cpp)
target_link_libraries(fuzz_case_reader PRIVATE hygear_io)
target_link_options(fuzz_case_reader PRIVATE -fsanitize=fuzzer)
set_target_properties(fuzz_case_reader PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# Seed corpus: every bundled case, copied (libFuzzer reads a folder of files).
file(GLOB _cases CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cases/*/case.yaml)
foreach(_case ${_cases})
  get_filename_component(_dir ${_case} DIRECTORY)
  get_filename_component(_name ${_dir} NAME)
  configure_file(${_case} ${PROJECT_BINARY_DIR}/fuzz/seed/${_name}.yaml COPYONLY)
endforeach()
