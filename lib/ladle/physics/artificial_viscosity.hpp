// SPDX-License-Identifier: MIT
#pragma once
/// Monaghan artificial viscosity, Eqs. (9)-(10) of the seed paper:
///   Pi_ij = ( -alpha c_ij phi_ij + beta phi_ij^2 ) / rho_ij  if x_ij . v_ij < 0, else 0,
///   phi_ij = h x_ij . v_ij / (r_ij^2 + eta^2),
/// with c_ij, rho_ij the pair means. The paper's text prints beta phi_ij; Monaghan's original
/// (and Liu & Liu 2003, the paper's Ref. [7]) has phi_ij^2, which is what is implemented.
namespace ladle {

struct ArtificialViscosity {
  double alpha = 0.01;
  double beta = 0.0;
  double h = 1.0;
  double eta2 = 0.01;  ///< eta^2, eta = eta_ratio * h

  double pi_ij(double xv, double r2, double c_mean, double rho_mean) const {
    if (xv >= 0.0) return 0.0;
    const double phi = h * xv / (r2 + eta2);
    return (-alpha * c_mean * phi + beta * phi * phi) / rho_mean;
  }
};

}  // namespace ladle
