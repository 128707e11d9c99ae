// Uses the GSL part: a known integral through the adapter, and a failure that must throw.
#include <fretting/gsl/adapter.hpp>

#include <cmath>
#include <cstdio>

int main() {
    // int_0^1 x^(-1/2) ln x dx = -4
    const auto r =
        fretting::gsl::qags([](double x) { return std::log(x) / std::sqrt(x); }, 0.0, 1.0);
    std::printf("qags: %.15f (error estimate %.1e, %zu evaluations)\n", r.value, r.abserr,
                r.evaluations);
    bool threw = false;
    try {
        (void)fretting::gsl::brent([](double x) { return x * x + 1.0; }, -1.0, 1.0, 0.0, 1e-12);
    } catch (const fretting::gsl::gsl_error& e) {
        threw = true;
        std::printf("brent without a sign change threw, as it must: %s\n", e.what());
    }
    return (std::abs(r.value + 4.0) < 1e-10 && threw) ? 0 : 1;
}
