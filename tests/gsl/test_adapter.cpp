// The thin GSL adapter: known integrals and roots, failures as exceptions (never abort),
// exceptions from callables, the error-handler policy, concurrency, bad arguments.
#include "catch.hpp"

#include <fretting/gsl/adapter.hpp>

#include <array>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace fg = fretting::gsl;

namespace {

constexpr double pi = 3.141592653589793238462643383279502884;
const double nan_value = std::numeric_limits<double>::quiet_NaN();

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

// A host's own, non-aborting error handler.
std::atomic<int> host_handler_calls{0};
void host_handler(const char*, const char*, int, int) {
    ++host_handler_calls;
}
void other_host_handler(const char*, const char*, int, int) {}

// Reads GSL's current error handler (and puts it back).
gsl_error_handler_t* current_handler() {
    gsl_error_handler_t* h = gsl_set_error_handler(nullptr);
    gsl_set_error_handler(h);
    return h;
}

// Restores GSL's default handler (nullptr) at the end of a test that changed it.
struct restore_default_handler {
    ~restore_default_handler() { gsl_set_error_handler(nullptr); }
};

// PV int_{-1}^{1} ds / (sqrt(1 - s^2) (s - t)) with s = sin(theta): PV int dtheta/(sin theta - t)
// over [-pi/2, pi/2]. With sin(theta) - sin(theta0) = 2 cos((theta + theta0)/2) sin((theta -
// theta0)/2), QAWC's f(theta) = (theta - theta0)/(sin theta - t) is smooth and free of
// cancellation near the pole theta0 = asin t.
fg::integration_result chebyshev_pv(double t) {
    const double theta0 = std::asin(t);
    auto f = [theta0](double theta) {
        const double d = theta - theta0;
        if (d == 0) return 1 / std::cos(theta0);
        return d / (2 * std::cos((theta + theta0) / 2) * std::sin(d / 2));
    };
    return fg::qawc(f, -pi / 2, pi / 2, theta0, {1e-12, 0, 1000});
}

}  // namespace

TEST_CASE("QAGS: int_0^1 x^(-1/2) log x dx = -4", "[gsl][adapter][qags]") {
    const auto r = fg::qags([](double x) { return std::log(x) / std::sqrt(x); }, 0, 1);
    CHECK(std::abs(r.value + 4) < 1e-12);
    CHECK(std::abs(r.value + 4) <= r.abserr);
    CHECK(r.abserr < 1e-12);
    CHECK(r.evaluations > 0);
    CHECK(r.evaluations % 21 == 0);  // QAGS uses the 21-point Kronrod rule

    // Reversed bounds give minus the integral; an empty interval gives 0.
    const auto back = fg::qags([](double x) { return std::log(x) / std::sqrt(x); }, 1, 0);
    CHECK(std::abs(back.value - 4) < 1e-12);
    CHECK(fg::qags([](double x) { return x; }, 0.5, 0.5).value == 0);
}

TEST_CASE("QAG and QAGIU on known integrals", "[gsl][adapter][qag]") {
    for (int key = 1; key <= 6; ++key) {
        const auto r = fg::qag([](double x) { return std::cos(10 * x); }, 0, 1, {}, key);
        CHECK(std::abs(r.value - std::sin(10.0) / 10) < 1e-12);
        CHECK(r.abserr < 1e-10);
    }
    const auto g = fg::qagiu([](double x) { return std::exp(-x * x); }, 0);
    CHECK(std::abs(g.value - std::sqrt(pi) / 2) < 1e-12);
    CHECK(g.evaluations > 0);
}

TEST_CASE("QAWC: smooth principal value PV int_{-1}^{1} dx/(x - c) = ln((1-c)/(1+c))",
          "[gsl][adapter][qawc]") {
    for (double c : {-0.95, -0.5, -0.1, 0.0, 0.2, 0.6, 0.99}) {
        const auto r = fg::qawc([](double) { return 1.0; }, -1, 1, c, {1e-13, 1e-12, 1000});
        const double exact = std::log((1 - c) / (1 + c));
        CHECK(std::abs(r.value - exact) < 1e-12 * (1 + std::abs(exact)));
        CHECK(r.evaluations > 0);
    }
    // A pole outside the interval: the ordinary integral ln((1 - c)/(-1 - c)).
    const auto out = fg::qawc([](double) { return 1.0; }, -1, 1, 3);
    CHECK(std::abs(out.value - std::log(0.5)) < 1e-12);
}

TEST_CASE("QAWC: PV int_{-1}^{1} ds / (sqrt(1-s^2) (s-t)) = 0 for |t| < 1",
          "[gsl][adapter][qawc]") {
    for (double t : {-0.99, -0.9, -0.5, 0.0, 0.3, 0.7, 0.9, 0.99}) {
        const auto r = chebyshev_pv(t);
        CHECK(std::abs(r.value) < 1e-12);
        CHECK(r.abserr < 1e-12);
    }
    // Directly, QAWC cannot take the end singularity: its Clenshaw-Curtis rule on the
    // subinterval containing the pole samples the ends, where 1/sqrt(1 - s^2) is infinite.
    // The adapter reports that as GSL_EBADFUNC naming the abscissa (no abort, no NaN result).
    try {
        fg::qawc([](double s) { return 1 / std::sqrt(1 - s * s); }, -1, 1, 0.3);
        FAIL("expected gsl_error");
    } catch (const fg::gsl_error& e) {
        CHECK(e.status() == GSL_EBADFUNC);
        CHECK(contains(e.reason(), "integrand returned inf at x = "));
        CHECK(e.routine() == "gsl_integration_qawc");
    }
}

TEST_CASE("QAWS: int_{-1}^{1} t ln(c+t)/sqrt(1-t^2) dt = pi (c - sqrt(c^2-1))",
          "[gsl][adapter][qaws]") {
    for (double c : {1.001, 1.01, 1.1, 1.5, 2.0, 5.0, 50.0}) {
        const auto r = fg::qaws([c](double t) { return t * std::log(c + t); }, -1, 1, -0.5, -0.5, 0,
                                0, {0, 1e-12, 1000});
        const double exact = pi * (c - std::sqrt(c * c - 1));
        CHECK(std::abs(r.value - exact) < 1e-12 * exact);
        CHECK(r.abserr < 1e-11 * exact);
    }
    // Logarithmic weights: int_0^1 log(x) dx = -1 (mu = 1), and int_0^1 x^(-1/2) log(1-x) dx
    // = (psi(1) - psi(3/2)) / (1/2) = 4 ln 2 - 4 (alpha = -1/2, nu = 1).
    CHECK(std::abs(fg::qaws([](double) { return 1.0; }, 0, 1, 0, 0, 1, 0).value + 1) < 1e-13);
    CHECK(std::abs(fg::qaws([](double) { return 1.0; }, 0, 1, -0.5, 0, 0, 1).value -
                   (4 * std::log(2.0) - 4)) < 1e-12);
}

TEST_CASE("Brent: cos x = x", "[gsl][adapter][brent]") {
    const auto r = fg::brent([](double x) { return std::cos(x) - x; }, 0, 1, 0, 1e-14);
    CHECK(std::abs(r.root - 0.73908513321516064166) < 1e-15);
    CHECK(r.lower <= r.root);
    CHECK(r.root <= r.upper);
    CHECK(r.upper - r.lower < 1e-14);
    CHECK(r.iterations > 0);
    CHECK(r.iterations < 20);
    CHECK(r.evaluations >= static_cast<std::size_t>(r.iterations));
    // An exact zero at an end is returned without iterating.
    const auto end = fg::brent([](double x) { return x - 1; }, 0, 1, 1e-12, 0);
    CHECK(end.root == 1);
    CHECK(end.iterations == 0);
}

TEST_CASE("hybrids: x^2 + y^2 = 4, x = y", "[gsl][adapter][hybrids]") {
    auto system = [](std::array<double, 2> x) {
        return std::array<double, 2>{x[0] * x[0] + x[1] * x[1] - 4, x[0] - x[1]};
    };
    const auto r = fg::hybrids(system, {1, 0.5}, 1e-14);
    CHECK(std::abs(r.x[0] - std::sqrt(2.0)) < 1e-14);
    CHECK(std::abs(r.x[1] - std::sqrt(2.0)) < 1e-14);
    CHECK(std::abs(r.f[0]) + std::abs(r.f[1]) < 1e-14);
    CHECK(r.iterations > 0);
    CHECK(r.evaluations > 0);
    // Rosenbrock's system (GSL manual): root (1, 1).
    auto rosenbrock = [](std::array<double, 2> x) {
        return std::array<double, 2>{1 - x[0], 10 * (x[1] - x[0] * x[0])};
    };
    const auto ro = fg::hybrids(rosenbrock, {-10, -5}, 1e-12);
    CHECK(std::abs(ro.x[0] - 1) < 1e-12);
    CHECK(std::abs(ro.x[1] - 1) < 1e-12);
    // Starting at the root: no iteration.
    CHECK(fg::hybrids(rosenbrock, {1, 1}, 1e-12).iterations == 0);
}

TEST_CASE("failing integrals throw gsl_error with GSL's reason, no abort",
          "[gsl][adapter][errors]") {
    // int_0^1 dx/x diverges.
    try {
        fg::qags([](double x) { return 1 / x; }, 0, 1);
        FAIL("expected gsl_error");
    } catch (const fg::gsl_error& e) {
        CHECK(e.status() != GSL_SUCCESS);
        CHECK(contains(e.what(), gsl_strerror(e.status())));
        CHECK(contains(e.what(), "gsl_integration_qags"));
        CHECK(contains(e.what(), e.reason()));
        CHECK(!e.reason().empty());
        CHECK(std::isfinite(e.value()));
        CHECK(contains(e.what(), "value = "));
    }
    // limit = 1 on an oscillatory integrand: GSL's own reason text arrives.
    try {
        fg::qag([](double x) { return std::sin(100 * x); }, 0, 10, {0, 1e-10, 1});
        FAIL("expected gsl_error");
    } catch (const fg::gsl_error& e) {
        CHECK(e.status() == GSL_EMAXITER);
        CHECK(e.reason() == "a maximum of one iteration was insufficient");
        CHECK(contains(e.what(), "a maximum of one iteration was insufficient"));
        CHECK(std::isfinite(e.abserr()));
    }
    // Too few subintervals for an endpoint singularity.
    try {
        fg::qags([](double x) { return std::log(x) / std::sqrt(x); }, 0, 1, {0, 1e-12, 3});
        FAIL("expected gsl_error");
    } catch (const fg::gsl_error& e) {
        CHECK(e.status() == GSL_EMAXITER);
        CHECK(contains(e.what(), "number of iterations was insufficient"));
    }
    // The error is a std::runtime_error too.
    CHECK_THROWS_AS(fg::qags([](double x) { return 1 / x; }, 0, 1), std::runtime_error);
}

TEST_CASE("root finders refuse or report instead of aborting", "[gsl][adapter][errors]") {
    try {
        fg::brent([](double x) { return x * x + 1; }, -1, 2, 0, 1e-12);
        FAIL("expected gsl_error");
    } catch (const fg::gsl_error& e) {
        CHECK(e.status() == GSL_EINVAL);
        CHECK(contains(e.reason(), "no sign change in [lower, upper] = [-1, 2]"));
        CHECK(contains(e.reason(), "f(lower) = 2, f(upper) = 5"));
    }
    // Too few iterations.
    try {
        fg::brent([](double x) { return std::cos(x) - x; }, 0, 1, 0, 1e-15, 2);
        FAIL("expected gsl_error");
    } catch (const fg::gsl_error& e) {
        CHECK(e.status() == GSL_EMAXITER);
        CHECK(contains(e.what(), "no convergence after max_iter = 2"));
    }
    // hybrids on a system without a root (x^2 + 1 = 0): no progress or no convergence.
    try {
        fg::hybrids(
            [](std::array<double, 2> x) {
                return std::array<double, 2>{x[0] * x[0] + 1, x[1]};
            },
            {0.5, 0.5}, 1e-12, 50);
        FAIL("expected gsl_error");
    } catch (const fg::gsl_error& e) {
        CHECK(e.status() != GSL_SUCCESS);
        CHECK(contains(e.what(), "gsl_multiroot_fsolver_hybrids"));
    }
}

TEST_CASE("exceptions from callables arrive unchanged", "[gsl][adapter][exceptions]") {
    struct custom {
        int code;
    };
    CHECK_THROWS_AS(fg::qags(
                        [](double x) -> double {
                            if (x > 0.5) throw std::runtime_error("integrand failed");
                            return x;
                        },
                        0, 1),
                    std::runtime_error);
    try {
        fg::qawc(
            [](double x) -> double {
                if (x > 0.1) throw custom{42};
                return x;
            },
            -1, 1, 0.5);
        FAIL("expected custom");
    } catch (const custom& c) {
        CHECK(c.code == 42);
    }
    CHECK_THROWS_AS(
        fg::qaws([](double) -> double { throw std::out_of_range("qaws"); }, 0, 1, -0.5, -0.5, 0, 0),
        std::out_of_range);
    CHECK_THROWS_AS(fg::brent(
                        [](double x) -> double {
                            if (x > 0.2 && x < 0.8) throw std::logic_error("inside");
                            return x - 0.5;
                        },
                        0, 1, 0, 1e-12),
                    std::logic_error);
    CHECK_THROWS_AS(fg::hybrids(
                        [](std::array<double, 2> x) -> std::array<double, 2> {
                            if (x[0] > 1.2) throw std::invalid_argument("system");
                            return {x[0] * x[0] - 2, x[1]};
                        },
                        {1, 0}, 1e-12),
                    std::invalid_argument);
    // An exception at a bracket end (evaluated by the adapter itself) propagates too.
    CHECK_THROWS_AS(
        fg::brent([](double) -> double { throw std::length_error("end"); }, 0, 1, 0, 1e-12),
        std::length_error);
    // Stateful callables are taken by reference: the count matches the reported evaluations.
    std::size_t calls = 0;
    auto counting = [&calls](double x) {
        ++calls;
        return x * x;
    };
    const auto r = fg::qag(counting, 0, 1, {}, 2);
    CHECK(calls == r.evaluations);
    CHECK(std::abs(r.value - 1.0 / 3) < 1e-15);
}

TEST_CASE("NaN or infinity from a callable is a gsl_error naming the abscissa",
          "[gsl][adapter][errors]") {
    try {
        fg::qags([](double x) { return x > 0.75 ? nan_value : x; }, 0, 1);
        FAIL("expected gsl_error");
    } catch (const fg::gsl_error& e) {
        CHECK(e.status() == GSL_EBADFUNC);
        CHECK(contains(e.reason(), "integrand returned nan at x = 0."));
    }
    try {
        fg::brent([](double x) { return x < 0.4 ? -1.0 : (x > 0.6 ? 1.0 : nan_value); }, 0, 1, 0,
                  1e-12);
        FAIL("expected gsl_error");
    } catch (const fg::gsl_error& e) {
        CHECK(e.status() == GSL_EBADFUNC);
        CHECK(contains(e.reason(), "function returned nan at x = 0.5"));
    }
    try {
        fg::brent([](double x) { return x == 0 ? nan_value : x; }, 0, 1, 0, 1e-12);
        FAIL("expected gsl_error");
    } catch (const fg::gsl_error& e) {
        CHECK(e.status() == GSL_EBADFUNC);
        CHECK(contains(e.reason(), "function returned nan at x = 0"));
    }
    try {
        fg::hybrids(
            [](std::array<double, 2> x) {
                return std::array<double, 2>{std::log(x[0]), x[1]};  // log of a negative
            },
            {-1, 0.5}, 1e-12);
        FAIL("expected gsl_error");
    } catch (const fg::gsl_error& e) {
        CHECK(e.status() == GSL_EBADFUNC);
        INFO(e.reason());
        CHECK(contains(e.reason(), "nan, 0.5) at x = (-1, 0.5)"));
    }
}

TEST_CASE("the host's error handler is restored after adapter calls", "[gsl][adapter][handler]") {
    restore_default_handler restore;
    // GSL's default (nullptr: abort) is restored too.
    gsl_set_error_handler(nullptr);
    CHECK(fg::qags([](double x) { return x; }, 0, 1).value == Approx(0.5));
    CHECK(current_handler() == nullptr);

    gsl_set_error_handler(&host_handler);
    host_handler_calls = 0;
    CHECK_THROWS_AS(fg::qags([](double x) { return 1 / x; }, 0, 1), fg::gsl_error);
    CHECK_THROWS_AS(fg::brent([](double x) { return x * x + 1; }, -1, 1, 0, 1e-12), fg::gsl_error);
    fg::brent([](double x) { return x - 0.25; }, 0, 1, 0, 1e-12);
    CHECK(host_handler_calls == 0);  // the adapter's failures do not reach the host's handler
    CHECK(gsl_set_error_handler(&host_handler) == &host_handler);

    // During a call (inside the integrand) the adapter's handler is installed; nested calls
    // count, and the host's handler is back only after the outermost call.
    gsl_error_handler_t* inside = nullptr;
    gsl_error_handler_t* after_nested = nullptr;
    fg::qags(
        [&](double x) {
            inside = current_handler();
            fg::qag([](double y) { return y; }, 0, 1);
            after_nested = current_handler();
            return x;
        },
        0, 1);
    CHECK(inside != &host_handler);
    CHECK(inside != nullptr);
    CHECK(after_nested == inside);
    CHECK(current_handler() == &host_handler);

    // GSL routines the host calls itself during an adapter call run with the non-aborting
    // handler: gsl_integration_workspace_alloc(0) reports GSL_EINVAL and returns NULL.
    bool returned_null = false;
    fg::qags(
        [&](double x) {
            returned_null = gsl_integration_workspace_alloc(0) == nullptr;
            return x;
        },
        0, 1);
    CHECK(returned_null);
    CHECK(host_handler_calls == 0);

    // A host that installs another handler while an adapter call is active keeps it.
    fg::qags(
        [&](double x) {
            gsl_set_error_handler(&other_host_handler);
            return x;
        },
        0, 1);
    CHECK(current_handler() == &other_host_handler);
}

TEST_CASE("concurrent calls from 8 threads give identical results", "[gsl][adapter][threads]") {
    restore_default_handler restore;
    gsl_set_error_handler(&host_handler);
    auto work = [] {
        std::array<double, 6> out{};
        out[0] = fg::qags([](double x) { return std::log(x) / std::sqrt(x); }, 0, 1).value;
        out[1] = chebyshev_pv(0.3).value;
        out[2] =
            fg::qaws([](double t) { return t * std::log(2 + t); }, -1, 1, -0.5, -0.5, 0, 0).value;
        out[3] = fg::brent([](double x) { return std::cos(x) - x; }, 0, 1, 0, 1e-14).root;
        out[4] = fg::hybrids(
                     [](std::array<double, 2> x) {
                         return std::array<double, 2>{x[0] * x[0] + x[1] * x[1] - 4, x[0] - x[1]};
                     },
                     {1, 0.5}, 1e-14)
                     .x[0];
        try {  // a failure inside the threads: thrown, not aborted
            fg::qags([](double x) { return 1 / x; }, 0, 1);
            out[5] = 0;
        } catch (const fg::gsl_error& e) {
            out[5] = e.status();
        }
        return out;
    };
    const auto reference = work();
    constexpr int threads = 8;
    constexpr int rounds = 5;
    std::vector<std::array<double, 6>> results(threads * rounds);
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) {
        pool.emplace_back([&results, &work, t] {
            for (int k = 0; k < rounds; ++k)
                results[static_cast<std::size_t>(t * rounds + k)] = work();
        });
    }
    for (auto& th : pool) th.join();
    for (const auto& r : results) CHECK(r == reference);
    CHECK(reference[5] != 0);
    CHECK(current_handler() == &host_handler);
}

TEST_CASE("bad arguments are refused with input_error", "[gsl][adapter][input]") {
    auto one = [](double) { return 1.0; };
    auto refused = [](auto&& call, const std::string& parameter) {
        try {
            call();
        } catch (const fretting::input_error& e) {
            return e.parameter() == parameter && contains(e.what(), "fretting::gsl::");
        }
        return false;
    };
    CHECK(refused([&] { fg::qags(one, nan_value, 1); }, "a"));
    CHECK(refused([&] { fg::qags(one, 0, std::numeric_limits<double>::infinity()); }, "b"));
    CHECK(refused([&] { fg::qags(one, 0, 1, {-1e-10, 1e-10, 100}); }, "tol.epsabs"));
    CHECK(refused([&] { fg::qags(one, 0, 1, {0, -1e-10, 100}); }, "tol.epsrel"));
    CHECK(refused([&] { fg::qags(one, 0, 1, {0, 1e-16, 100}); }, "tol.epsrel"));
    CHECK(refused([&] { fg::qags(one, 0, 1, {0, nan_value, 100}); }, "tol.epsrel"));
    CHECK(refused([&] { fg::qags(one, 0, 1, {0, 1e-10, 0}); }, "tol.limit"));
    CHECK(refused([&] { fg::qag(one, 0, 1, {}, 7); }, "key"));
    CHECK(refused([&] { fg::qag(one, 0, 1, {}, 0); }, "key"));
    CHECK(refused([&] { fg::qagiu(one, nan_value); }, "a"));
    CHECK(refused([&] { fg::qawc(one, 1, -1, 0); }, "b"));
    CHECK(refused([&] { fg::qawc(one, -1, 1, 1); }, "c"));
    CHECK(refused([&] { fg::qawc(one, -1, 1, nan_value); }, "c"));
    CHECK(refused([&] { fg::qaws(one, 0, 0, 0, 0, 0, 0); }, "b"));
    CHECK(refused([&] { fg::qaws(one, 0, 1, -1, 0, 0, 0); }, "alpha"));
    CHECK(refused([&] { fg::qaws(one, 0, 1, 0, nan_value, 0, 0); }, "beta"));
    CHECK(refused([&] { fg::qaws(one, 0, 1, 0, 0, 2, 0); }, "mu"));
    CHECK(refused([&] { fg::qaws(one, 0, 1, 0, 0, 0, -1); }, "nu"));
    auto lin = [](double x) { return x - 0.5; };
    CHECK(refused([&] { fg::brent(lin, 1, 0, 0, 1e-12); }, "upper"));
    CHECK(refused([&] { fg::brent(lin, 0, 0, 0, 1e-12); }, "upper"));
    CHECK(refused([&] { fg::brent(lin, nan_value, 1, 0, 1e-12); }, "lower"));
    CHECK(refused([&] { fg::brent(lin, 0, 1, -1, 1e-12); }, "epsabs"));
    CHECK(refused([&] { fg::brent(lin, 0, 1, 0, 0); }, "epsrel"));
    CHECK(refused([&] { fg::brent(lin, 0, 1, 0, 1e-12, 0); }, "max_iter"));
    auto sys = [](std::array<double, 2> x) { return x; };
    CHECK(refused([&] { fg::hybrids(sys, {nan_value, 0}, 1e-12); }, "x0[0]"));
    CHECK(refused([&] { fg::hybrids(sys, {0, 1}, 0); }, "epsabs"));
    CHECK(refused([&] { fg::hybrids(sys, {0, 1}, 1e-12, 0); }, "max_iter"));
    // The message names function, parameter, value and range.
    try {
        fg::qags(one, 0, 1, {0, 1e-10, 0});
    } catch (const fretting::input_error& e) {
        CHECK(std::string(e.what()) ==
              "fretting::gsl::qags: tol.limit = 0 is outside the allowed range limit >= 1 "
              "(number of subintervals of the workspace)");
    }
}
