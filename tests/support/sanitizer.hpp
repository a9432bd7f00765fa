#pragma once
// Whether this build has AddressSanitizer (CLOD_SANITIZE, scripts/sanitize). The few tests that
// must behave differently under it test this, and say why.
namespace clod::test {

#if defined(__SANITIZE_ADDRESS__)  // GCC
inline constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)  // clang
#if __has_feature(address_sanitizer)
inline constexpr bool kAddressSanitizer = true;
#else
inline constexpr bool kAddressSanitizer = false;
#endif
#else
inline constexpr bool kAddressSanitizer = false;
#endif

}  // namespace clod::test
