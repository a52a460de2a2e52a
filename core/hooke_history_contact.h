#pragma once
// The contact law of two touching spheres i, j: LIGGGHTS's `model hooke/stiffness
// tangential history` with its default options (docs/pair_gran_fdem.md), on plain numbers
// so that it can be tested without LIGGGHTS and the pair style's lean loop only gathers
// the pair, calls this, and scatters the result.
//
// Why every expression is written out, component by component: the lean loop must give
// the bits of LIGGGHTS's packaged loop, which rounds each product, sum and quotient in
// this order. A vector library would be free to group the sums of a dot or cross product
// otherwise; regrouping an expression here (or writing 0 + x as x, which differ for
// x = −0) changes bits that tests/plugin compares (PluginContactLoop).
//
// Inline: the pair style calls it once per touching pair and step.
#include <cmath>

namespace fdem {

// Two spheres touch when their centres are closer than the sum of the radii, as LIGGGHTS
// decides (rsq = |x_i − x_j|²): pairs at zero overlap or apart exert nothing.
inline bool spheres_touch(double rsq, double radsum) { return rsq < radsum * radsum; }

// The model's coefficients for the pair's types: k_n, k_t (already divided by LAMMPS's
// pressure unit factor), the damping coefficients per unit effective mass, and μ.
struct HookeHistoryCoefficients {
  double kn, kt, gamman, gammat, mu;
};

// A touching pair (spheres_touch): del = x_i − x_j, rsq = |del|², the radii, the
// velocities and angular velocities (3 each), the effective mass.
struct HookeHistoryPair {
  const double* del;
  double rsq;
  double radi, radj;
  const double *vi, *vj, *omegai, *omegaj;
  double meff;
};

// What the contact exerts on i and on j: forces and torques (about each sphere's centre).
struct HookeHistoryForces {
  double fi[3], fj[3], ti[3], tj[3];
};

// Normal force: spring k_n on the overlap δ = r_i + r_j − r and dashpot m_eff γ_n on the
// normal velocity. Tangential force: spring k_t on the tangential displacement ξ (`shear`,
// the pair's history), which, when `update_history`, grows by the tangential velocity at
// the contact × dt and is projected on the contact plane; limited by Coulomb friction
// μ |F_n| (ξ then shortened to the limit, when updated), else with its dashpot m_eff γ_t.
// The contact point is at the contact radii r_i − δ/2, r_j − δ/2 from the centres.
inline HookeHistoryForces hooke_history_contact(const HookeHistoryPair& p,
                                                const HookeHistoryCoefficients& c, double dt,
                                                bool update_history, double* shear) {
  const double delx = p.del[0], dely = p.del[1], delz = p.del[2];
  const double r = std::sqrt(p.rsq), rinv = 1.0 / r;
  const double enx = delx * rinv, eny = dely * rinv, enz = delz * rinv;

  // Relative velocity at the contact: normal part, tangential part with the spheres'
  // rotation at the contact radii (LIGGGHTS's default surface model).
  const double *vi = p.vi, *vj = p.vj, *wi = p.omegai, *wj = p.omegaj;
  const double vr1 = vi[0] - vj[0], vr2 = vi[1] - vj[1], vr3 = vi[2] - vj[2];
  const double vn = vr1 * enx + vr2 * eny + vr3 * enz;
  const double vt1 = vr1 - vn * enx, vt2 = vr2 - vn * eny, vt3 = vr3 - vn * enz;
  const double deltan = (p.radi + p.radj) - r;
  const double cri = p.radi - 0.5 * deltan, crj = p.radj - 0.5 * deltan;
  const double wr1 = (cri * wi[0] + crj * wj[0]) * rinv;
  const double wr2 = (cri * wi[1] + crj * wj[1]) * rinv;
  const double wr3 = (cri * wi[2] + crj * wj[2]) * rinv;
  const double vtr1 = vt1 - (delz * wr2 - dely * wr3);
  const double vtr2 = vt2 - (delx * wr3 - delz * wr1);
  const double vtr3 = vt3 - (dely * wr1 - delx * wr2);

  // Normal force.
  const double kt = c.kt;
  const double gamman = p.meff * c.gamman;
  const double gammat = p.meff * c.gammat;
  const double fn = -gamman * vn + c.kn * deltan;
  HookeHistoryForces out{{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}};
  double* const fi = out.fi;
  double* const fj = out.fj;
  fi[0] += fn * enx;
  fi[1] += fn * eny;
  fi[2] += fn * enz;
  fj[0] += -fi[0];
  fj[1] += -fi[1];
  fj[2] += -fi[2];

  // Tangential force.
  if (update_history) {
    shear[0] += vtr1 * dt;
    shear[1] += vtr2 * dt;
    shear[2] += vtr3 * dt;
    const double rsht = shear[0] * enx + shear[1] * eny + shear[2] * enz;
    shear[0] -= rsht * enx;
    shear[1] -= rsht * eny;
    shear[2] -= rsht * enz;
  }
  const double shrmag =
      std::sqrt(shear[0] * shear[0] + shear[1] * shear[1] + shear[2] * shear[2]);
  double ft1 = -(kt * shear[0]), ft2 = -(kt * shear[1]), ft3 = -(kt * shear[2]);
  const double ft_shear = kt * shrmag;
  const double ft_friction = c.mu * std::fabs(fn);
  if (ft_shear > ft_friction) {
    if (shrmag != 0.0) {
      const double ratio = ft_friction / ft_shear;
      ft1 *= ratio;
      ft2 *= ratio;
      ft3 *= ratio;
      if (update_history) {
        shear[0] = -ft1 / kt;
        shear[1] = -ft2 / kt;
        shear[2] = -ft3 / kt;
      }
    } else {
      ft1 = ft2 = ft3 = 0.0;
    }
  } else {
    ft1 -= gammat * vtr1;
    ft2 -= gammat * vtr2;
    ft3 -= gammat * vtr3;
  }

  // Torques: the tangential force at the contact radii.
  const double tor1 = eny * ft3 - enz * ft2;
  const double tor2 = enz * ft1 - enx * ft3;
  const double tor3 = enx * ft2 - eny * ft1;
  out.ti[0] += -cri * tor1;
  out.ti[1] += -cri * tor2;
  out.ti[2] += -cri * tor3;
  out.tj[0] += -crj * tor1;
  out.tj[1] += -crj * tor2;
  out.tj[2] += -crj * tor3;
  fi[0] += ft1;
  fi[1] += ft2;
  fi[2] += ft3;
  fj[0] += -ft1;
  fj[1] += -ft2;
  fj[2] += -ft3;
  return out;
}

}  // namespace fdem
