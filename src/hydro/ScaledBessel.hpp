#pragma once
// Exponentially scaled modified Bessel functions of orders 0 and 1 (the radial functions of the Trefftz
// solutions (64) and (66)), accurate to about 1e-15 relative for every x.

namespace monotower {
namespace waves {
/// e^x K_0(x), e^x K_1(x), x > 0: power series below 2, Steed's continued fraction (Temme) above;
/// relative accuracy about 1e-15 (std::cyl_bessel_k underflows for x > ~700 and is 20x slower).
void bessel_k01_scaled(double x, double& k0e, double& k1e);
/// e^{-x} I_0(x), e^{-x} I_1(x), x >= 0: power series below 2, Chebyshev tables to 32, Hankel's series above.
void bessel_i01_scaled(double x, double& i0e, double& i1e);
}  // namespace waves
}  // namespace monotower
