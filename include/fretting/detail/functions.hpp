// fretting — exact solutions for worn flat fretting contacts (Faanes 1996).
// SPDX-License-Identifier: MIT
//
// Small elementary functions and checks shared by several headers of the core.
#ifndef FRETTING_DETAIL_FUNCTIONS_HPP
#define FRETTING_DETAIL_FUNCTIONS_HPP

#include <fretting/error.hpp>

#include <cmath>

namespace fretting {
namespace detail {

/// ln cosh(y) with full relative accuracy for small |y| (log1p(2 sinh(y/2)^2) ~ y^2/2) and
/// without overflow for large |y| (|y| + log1p(exp(-2|y|)) - ln 2).
template <class Real>
Real log_cosh(const Real& y) {
    using std::abs;
    using std::exp;
    using std::log;
    using std::log1p;
    using std::sinh;
    const Real v = abs(y);
    if (v < Real(1)) {
        const Real sh = sinh(v / Real(2));
        return log1p(Real(2) * sh * sh);
    }
    return v + log1p(exp(-Real(2) * v)) - log(Real(2));
}

/// Refuses a pad-centred position xi = x/a outside the closed contact [-1, 1] (NaN included).
template <class Real>
void check_pad_position(const char* function, const Real& xi) {
    using std::abs;
    require(is_finite(xi) && abs(xi) <= Real(1), function, "xi", xi, "-1 <= xi <= 1",
            "pad-centred position x/a inside the contact");
}

}  // namespace detail
}  // namespace fretting

#endif
