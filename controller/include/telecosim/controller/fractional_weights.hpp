#pragma once
/// @file
/// Convolution weights of discrete fractional operators of real order q
/// (q > 0: derivative, q < 0: integral of order -q).
///
/// A discrete operator of order q acts on samples x_k = x(k h) as
///   (D^q x)_n ~= h^-q * sum_{k=0}^{n} w_k x_{n-k},
/// where the w_k are the power-series coefficients of a generating function
/// w(z) = sum_k w_k z^k (z = the backward shift):
/// - Grunwald-Letnikov (first order): w(z) = (1 - z)^q, computed by the
///   recursion c_0 = 1, c_k = c_{k-1} (1 - (q+1)/k).
/// - Lubich's second-order (BDF2) weights: w(z) = (3/2 - 2z + z^2/2)^q.
///
/// **The paper's eq. 12 is wrong for the integral.** It writes the fractional
/// integral as h^lambda * sum binom(lambda, k) e_{n-k}, the coefficients of
/// (1 + z)^lambda. On e = 1 that sum tends to 2^lambda h^lambda (it vanishes
/// as h -> 0) instead of t^lambda / Gamma(1 + lambda): it integrates nothing.
/// The fractional integral of order lambda is the operator of order -lambda,
/// whose GL weights are c_k = c_{k-1} (k - 1 + lambda) / k (all positive,
/// summing to the Riemann sum of the kernel t^(lambda-1)/Gamma(lambda)). The
/// paper's derivative weights, (-1)^k binom(mu, k), are the GL weights of
/// order mu and are right.

#include <cstddef>
#include <vector>

namespace telecosim::controller {

/// The first `count` Grunwald-Letnikov weights of order q, c_k of (1 - z)^q.
[[nodiscard]] std::vector<double> grunwald_letnikov_weights(double q, std::size_t count);

/// The first `count` second-order (Lubich, BDF2) weights of order q, the
/// coefficients of (3/2 - 2z + z^2/2)^q, by J.C.P. Miller's recursion for
/// powers of a polynomial.
[[nodiscard]] std::vector<double> lubich2_weights(double q, std::size_t count);

/// The paper's eq. 12 integral weights, binom(lambda, k), kept only to
/// document (and test) why they are wrong. Do not use them to integrate.
[[nodiscard]] std::vector<double> paper_eq12_integral_weights(double lambda, std::size_t count);

}  // namespace telecosim::controller
