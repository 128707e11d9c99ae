// Prints the material constants A (eqn 2a) and beta (eqn 2b) of a steel pad on a duralumin
// specimen, in plane strain and plane stress.
#include <fretting/materials.hpp>

#include <cstdio>

int main() {
    using fretting::material;
    using fretting::plane_state;
    const material<> steel{210e9, 0.30};  // E (Pa), nu
    const material<> duralumin{72e9, 0.33};
    std::printf("Steel pad (E = 210 GPa, nu = 0.30) on duralumin (E = 72 GPa, nu = 0.33)\n");
    for (const auto state : {plane_state::plane_strain, plane_state::plane_stress}) {
        const double A = fretting::compliance_A(steel, duralumin, state);
        const double beta = fretting::dundurs_beta(steel, duralumin, state);
        std::printf("  %-12s  A = %.6e 1/Pa   beta = %+.5f\n",
                    state == plane_state::plane_strain ? "plane strain" : "plane stress", A, beta);
    }
    std::printf("  (the paper quotes beta = -0.11 for steel on duralumin, Hills et al. 1993)\n");
    return 0;
}
