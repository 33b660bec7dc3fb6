#pragma once
// How orehold's numbers become LAMMPS 2021's (pair_style granular, fix wall/gran, units si,
// dimension 2). Both codes then compute the same forces; README.md, "Taking a scenario to LAMMPS".
//
// Units: orehold is per metre of thickness (kg/m, N/m, N/m per m). LAMMPS's 2D discs carry no
// thickness, so the same numbers are used as they are: mass kg := kg/m, force N := N/m,
// stiffness N/m := N/m per m, dashpot N s/m := N s/m per m. Only the density differs, because
// LAMMPS 2021 (set/read_data, atom_style sphere) computes a disc's mass as (4/3) pi r^3 rho even
// in 2D: the data file's density is chosen so that this gives orehold's m = pi r^2 rho_orehold.
// fix nve/sphere disc gives I = m r^2 / 2, orehold's disc inertia.
//
// Damping: orehold's dashpot is C = 2 zeta sqrt(m_eff K); LAMMPS's `damping tsuji` is
// C = a(e) sqrt(m_eff K) with a(e) = 1.2728 - 4.2783 e + 11.087 e^2 - 22.348 e^3 + 27.467 e^4
// - 18.022 e^5 + 4.8218 e^6, e the value given to `hooke`. So the deck gives the e with
// a(e) = 2 zeta. a falls monotonically from 11.33 at e = -0.5 to 3e-4 at e = 1; critical damping
// (zeta = 1, a = 2) needs e = -0.12: LAMMPS does not check the sign, and e is not a restitution
// there, only the polynomial's argument. The tangential dashpot is `xgammat` times the normal one,
// so xgammat = zeta_t sqrt(kappa) / zeta_n (orehold: C_t = 2 zeta_t sqrt(m_eff kappa K_n)).

#include <string>

namespace oh {

/// LAMMPS's Tsuji polynomial: the dashpot prefactor a for the `hooke` damping argument e.
double tsujiPrefactor(double e);

/// The `hooke` damping argument e for which tsujiPrefactor(e) = 2 zeta; NaN where 2 zeta is
/// outside tsujiPrefactor's range on [-0.5, 1] (zeta in [1.5e-4, 5.66]).
double tsujiArgumentForDampingRatio(double zeta);

/// The LAMMPS name part for an orehold wall: its name with every character but letters, digits and
/// '_' made '_'. The deck's fix for wall "bottom" is w_bottom, its dump columns f_w_bottom[...].
std::string lammpsWallId(const std::string& name);

/// The density to write in a LAMMPS 2021 data file for a disc of mass m_kg_m (kg/m) and radius r.
double lammpsDiscDensity(double mass_kg_m, double radius_m);

} // namespace oh
