#pragma once
/// The size of the large test inputs in this build. The sanitizer build (ROTKIT_SANITIZE, which
/// defines ROTKIT_SANITIZED for the tests) runs the instrumented code several times slower, so
/// its large inputs are a fifth as long: still many blocks for the block-parallel reader and the
/// writer thread, which is what they are large for.
namespace rotkit::testing {

#ifdef ROTKIT_SANITIZED
inline constexpr bool kSanitizedBuild = true;
#else
inline constexpr bool kSanitizedBuild = false;
#endif

/// `rows` in the Release build, a fifth of them in the sanitizer build.
constexpr int large_input_rows(int rows) {
  return kSanitizedBuild ? rows / 5 : rows;
}

}  // namespace rotkit::testing
