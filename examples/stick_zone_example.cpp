// Ten lines: loads and materials -> stick zone and shear at chosen points (steel pad on duralumin).
#include <fretting/materials.hpp>
#include <fretting/shear.hpp>
#include <cstdio>
int main() {
    const fretting::material<> steel{210e9, 0.3}, dural{72e9, 0.33};
    const double P = 1000, Q = 400, a = 0.635e-3, f = 0.6;  // N/m, N/m, m, friction coefficient
    const double beta = fretting::dundurs_beta(steel, dural, fretting::plane_state::plane_strain);
    const auto s = fretting::solve_stick_zone(Q / (f * P), beta / f);  // eqns (10a) + (12)
    std::printf("beta = %.4f  stick zone [%.4f, %.4f] a\n", beta, s.lower(), s.upper());
    for (double xi : {-1.0, -0.5, 0.0, 0.5, 1.0})  // pad-centred x/a; q in Pa, p0 = P/(2a)
        std::printf("x/a = %+.2f  q = %.4g Pa\n", xi, fretting::shear(s, xi) * f * P / (2 * a));
}
