// std::from_chars for double, also where the standard library lacks it. GCC's libstdc++ has
// it; libc++ 14 (clang 14's, emscripten 3.1.6's: the web build) has only the integer
// overloads. There, strtod (musl's is correctly rounded; the "C" locale is the only one) is
// limited to what from_chars reads: no leading space or '+', no hexadecimal ("0x1p3" reads
// as 0 followed by "x1p3", as from_chars reads it), ERANGE as result_out_of_range.
#pragma once

#include <cerrno>
#include <cctype>
#include <charconv>
#include <cstdlib>
#include <string>
#include <system_error>

namespace midair::detail {

inline std::from_chars_result parse_double(const char* first, const char* last, double& value) {
#if defined(__cpp_lib_to_chars) || defined(__GLIBCXX__)
    return std::from_chars(first, last, value);
#else
    const char* p = first;
    if (p != last && *p == '-') ++p;
    if (p == last || !(std::isdigit(static_cast<unsigned char>(*p)) || *p == '.' || *p == 'i' || *p == 'I' || *p == 'n' || *p == 'N'))
        return {first, std::errc::invalid_argument};
    if (p + 1 < last && p[0] == '0' && (p[1] == 'x' || p[1] == 'X')) {
        value = *first == '-' ? -0.0 : 0.0;
        return {p + 1, std::errc()};
    }
    const std::string text(first, last);
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(text.c_str(), &end);
    const char* stop = first + (end - text.c_str());
    if (stop == first) return {first, std::errc::invalid_argument};
    if (errno == ERANGE) return {stop, std::errc::result_out_of_range};
    value = v;
    return {stop, std::errc()};
#endif
}

}  // namespace midair::detail
