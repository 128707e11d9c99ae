// Shared by the bad-input catalogues (tests/core/test_bad_input.cpp,
// tests/gsl/test_bad_input_gsl.cpp): the values refused and the check of one refusal.
#ifndef FRETTING_TESTS_REFUSAL_HPP
#define FRETTING_TESTS_REFUSAL_HPP

#include "catch.hpp"

#include <fretting/error.hpp>

#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace refusal {

const double nan_v = std::numeric_limits<double>::quiet_NaN();
const double inf_v = std::numeric_limits<double>::infinity();

/// A refused value and its text in the message (the library prints the shortest exact form).
struct bad {
    double value;
    const char* text;
};

inline const std::vector<bad>& nonfinite() {
    static const std::vector<bad> values = {{nan_v, "nan"}, {inf_v, "inf"}, {-inf_v, "-inf"}};
    return values;
}

inline std::vector<bad> with_nonfinite(std::vector<bad> values) {
    values.insert(values.end(), nonfinite().begin(), nonfinite().end());
    return values;
}

inline bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

/// Runs `call` and checks that it throws fretting::input_error with this function, parameter,
/// value text, and an allowed range containing `allowed`; that what() reads
/// "function: parameter = value is outside the allowed range ALLOWED..." and that the
/// exception is a std::domain_error.
template <class F>
void refuses(F&& call, const char* expression, const std::string& function,
             const std::string& parameter, const std::string& value, const std::string& allowed) {
    INFO("call: " << expression << "  [expected " << function << ": " << parameter << " = " << value
                  << "]");
    static_assert(std::is_base_of<std::domain_error, fretting::input_error>::value,
                  "input_error is a std::domain_error");
    try {
        call();
        FAIL_CHECK("accepted: no exception thrown");
    } catch (const fretting::input_error& e) {
        const std::string what = e.what();
        INFO("what(): " << what);
        CHECK(e.function() == function);
        CHECK(e.parameter() == parameter);
        CHECK(e.value() == value);
        CHECK(contains(e.allowed(), allowed));
        CHECK(what.rfind(
                  function + ": " + parameter + " = " + value + " is outside the allowed range ",
                  0) == 0);
        CHECK(contains(what, allowed));
    } catch (const std::exception& e) {
        FAIL_CHECK("wrong exception type, what(): " << e.what());
    }
}

/// A lighter check for the per-topic tests: input_error naming this parameter and value.
template <class F>
void check_refusal(F&& call, const std::string& parameter, const std::string& value) {
    try {
        call();
        FAIL("no input_error for " << parameter << " = " << value);
    } catch (const fretting::input_error& e) {
        INFO(e.what());
        CHECK(e.parameter() == parameter);
        CHECK(e.value() == value);
        CHECK(std::string(e.what()).find(parameter + " = " + value) != std::string::npos);
    }
}

}  // namespace refusal

#define REFUSES(expr, function, parameter, value, allowed) \
    refusal::refuses([&] { (void)(expr); }, #expr, function, parameter, value, allowed)

#endif
