// Fig. 7 of Faanes (1996): mode I stress intensity factor of a fretting crack at the leading edge
// (xi = -1, the paper's x = -a + e), perpendicular to the surface, against its depth c/(2a), for
// Q = P/2 (tau = 1/(2f)), beta = -0.11 and Table 1's friction coefficients.
//
// K_I is normalised by p0 sqrt(pi c): P, Q and p0 are the same in all six cases, only f changes
// (f = 0.5 is full slip). DDT with 256 points, Richardson-extrapolated with 128 points
// (fretting/crack.hpp; error < 1e-4 in these units, docs/section4.md).
//
// Writes fig7.csv into the directory given as the first argument (default: the current one):
// header line, then c/(2a) and one K_I/(p0 sqrt(pi c)) column per f. Plot: examples/plots/fig7.gp.
#include <fretting/crack.hpp>
#include <fretting/stick_zone.hpp>

#include <cmath>
#include <cstdio>
#include <exception>
#include <string>

int main(int argc, char** argv) {
    try {
        const std::string dir = argc > 1 ? std::string(argv[1]) + "/" : std::string();
        const std::string path = dir + "fig7.csv";
        std::FILE* out = std::fopen(path.c_str(), "w");
        if (!out) {
            std::fprintf(stderr, "paper_fig7: cannot write %s\n", path.c_str());
            return 1;
        }
        const double fs[] = {0.5, 0.5556, 0.625, 0.7143, 0.8333, 1.0};
        const double beta = -0.11, pi = 3.141592653589793;
        static const auto fine = fretting::make_edge_crack_rule<256, double>();
        static const auto coarse = fretting::make_edge_crack_rule<128, double>();
        fretting::stick_zone<double> zones[6];
        std::fprintf(out, "c_over_2a");
        for (int j = 0; j < 6; ++j) {
            const double tau = 2.0 * fs[j] > 1.0 ? 0.5 / fs[j] : 1.0;
            zones[j] = fretting::solve_stick_zone(tau, beta / fs[j]);
            std::fprintf(out, ",KI_f%.4g", fs[j]);
        }
        std::fprintf(out, "\n");
        std::printf("Fig. 7: K_I/(p0 sqrt(pi c)) at the leading edge, Q = P/2, beta = -0.11\n");
        std::printf("  c/2a  ");
        for (double f : fs) std::printf("  f=%-7.4g", f);
        std::printf("\n");
        for (int i = 1; i <= 100; ++i) {
            const double c2a = 0.01 * i, c = 2.0 * c2a;  // c in units of a
            std::fprintf(out, "%.3f", c2a);
            const bool show = i == 1 || i == 2 || i == 5 || i % 10 == 0;
            if (show) std::printf("  %.2f ", c2a);
            for (int j = 0; j < 6; ++j) {
                const double kf = fretting::fretting_crack_sif<256>(fine, zones[j], fs[j], c).K_I;
                const double kc = fretting::fretting_crack_sif<128>(coarse, zones[j], fs[j], c).K_I;
                const double K = (4.0 * kf - kc) / 3.0 / std::sqrt(pi * c);
                std::fprintf(out, ",%.6f", K);
                if (show) std::printf("  %+.5f ", K);
            }
            std::fprintf(out, "\n");
            if (show) std::printf("\n");
        }
        std::fclose(out);
        std::printf("K_I < 0: the crack faces would close (no crack-face contact analysis)\n");
        std::printf("wrote %s\n", path.c_str());
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "paper_fig7: %s\n", e.what());
        return 1;
    }
}
