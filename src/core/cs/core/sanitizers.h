#pragma once
// Whether this build runs under AddressSanitizer. GCC defines __SANITIZE_ADDRESS__; clang
// (the sanitizer and libFuzzer build in CI) says it through __has_feature instead.
namespace cs {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kAddressSanitizer = true;
#else
inline constexpr bool kAddressSanitizer = false;
#endif
#else
inline constexpr bool kAddressSanitizer = false;
#endif

}  // namespace cs

// CS_ADDRESS_SANITIZER: the same for the preprocessor (to include the sanitizers' interface).
#if defined(__SANITIZE_ADDRESS__)
#define CS_ADDRESS_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define CS_ADDRESS_SANITIZER 1
#endif
#endif
