#pragma once
/// \file The libFuzzer entry point of one target of fuzz/targets.hpp: FOWT_FUZZ_HARNESS(name) in
/// fuzz/fuzz_<name>.cpp. An exception outside the target's contract is reported with its type and
/// message, then abort(): libFuzzer saves the input as a crash (docs/fuzzing.md).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <typeinfo>

#include "fuzz/targets.hpp"

namespace fowt::fuzz {

inline int run_harness(const char* name, const std::uint8_t* data, std::size_t size) {
  static const Target& t = target(name);
  try {
    (void)feed(t, std::string(reinterpret_cast<const char*>(data), size));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_%s: FINDING: %s escaped the reader: %s\n", name, typeid(e).name(), e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "fuzz_%s: FINDING: a non-standard exception escaped the reader\n", name);
    std::abort();
  }
  return 0;
}

}  // namespace fowt::fuzz

#define FOWT_FUZZ_HARNESS(NAME)                                                          \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {   \
    return fowt::fuzz::run_harness(#NAME, data, size);                                   \
  }
