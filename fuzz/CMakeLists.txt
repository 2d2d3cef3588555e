# The readers as fuzz targets (targets.cpp): a library for the libFuzzer harnesses below and for the
# regression test that replays tests/fuzz_regressions/ in every build (tests/fuzz/).
add_library(fowt_fuzz_targets STATIC ${CMAKE_CURRENT_SOURCE_DIR}/targets.cpp)
target_link_libraries(fowt_fuzz_targets PUBLIC fowt_io)
target_compile_definitions(fowt_fuzz_targets PRIVATE FOWT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# FOWT_FUZZ=ON (clang): one libFuzzer executable per target, bin/fuzz_<target>; `cmake --build
# BUILD --target fuzzers` builds them and only the libraries they need (make fuzz-short, docs/fuzzing.md).
if(FOWT_FUZZ)
  add_custom_target(fuzzers)
  file(GLOB harnesses CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
  foreach(h IN LISTS harnesses)
    get_filename_component(name ${h} NAME_WE)
    add_executable(${name} ${h})
    target_link_libraries(${name} PRIVATE fowt_fuzz_targets)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzzers ${name})
  endforeach()
endif()
