#pragma once
// A contact law is four sub-models in fixed slots, normal -> damping -> tangential -> rolling,
// each picked by name (the LAMMPS granular layout). ContactLawDef is what a scenario writes;
// resolveContactLaw() validates it and turns it into the numbers the step uses.
#include <optional>
#include <string>
#include <vector>

#include "contact_law/mixing.h"
#include "contact_law/normal.h"
#include "contact_law/rolling.h"
#include "contact_law/tangential.h"
#include "material.h"

namespace oh {

struct ContactLawDef {
    std::string normal = "hertz_line";  ///< hertz_line | hooke | hertz (spheres)
    std::optional<double> normal_stiffness_n_m; ///< K_n per metre of thickness, N/m (required by hooke)

    std::string damping = "ratio";      ///< ratio | restitution | none
    double damping_ratio = 1.0;         ///< zeta of critical, normal (the paper: critical)
    double restitution = 0.5;           ///< e, when damping = restitution
    /// Tangential dashpot ratio of critical (the paper: critical). C_t is set from the
    /// translational m_eff; the time step accounts for the tangential mode's smaller mass, which
    /// is what keeps a critical tangential dashpot stable (README.md, "Tangential damping").
    double tangential_damping_ratio = 1.0;

    std::string tangential = "linear_history"; ///< linear_history | none | mindlin (with hertz)
    /// K_t / K_n. Absent: Mindlin's no-slip ratio 2(1-nu)/(2-nu) for the particle's nu.
    std::optional<double> stiffness_ratio;
    /// spring_dashpot and paper_literal: the reading report/calibration.md picked (12 seeds).
    std::string slip_reset = "spring_dashpot"; ///< spring | spring_dashpot
    double friction_particle_deg = 34;  ///< particle-particle friction angle (the paper: 34 deg)
    double friction_wall_deg = 30;      ///< particle-wall friction angle (the paper: 30 deg)

    std::string rolling = "paper_literal"; ///< none | paper_reduced | paper_literal | constant_torque | epsd
    double rolling_limit_mgr = 2.5;     ///< alpha in M_lim = alpha m g r (paper caps)
    double rolling_friction = 0.1;      ///< mu_r (Ai types A and C)
    double rolling_damping_ratio = 0.3; ///< eta_r of the epsd dashpot
    /// f of Ai et al. (2011), eq. 25: 1 keeps the epsd dashpot at full mobilisation, 0 drops it
    /// (Lethe, LIGGGHTS).
    double rolling_limit_damping = 0.0;
    /// hertz: the largest expected impact speed, m/s; the time step takes Hertz's stiffness at the
    /// peak overlap of such an impact (time_step.h).
    double impact_velocity_m_s = 1.0;
};

struct ContactLaw {
    NormalModel normal;
    double k_n_pp = 0;  ///< particle-particle K_n, N/m per metre
    double k_n_pw = 0;  ///< particle-wall K_n, N/m per metre
    double zeta_n = 0, zeta_t = 0;
    bool friction = true;
    double kappa = 0;   ///< K_t / K_n
    SlipReset reset = SlipReset::spring;
    double mu_pp = 0, mu_pw = 0;
    RollingModel rolling = RollingModel::none;
    double alpha = 0, mu_r = 0, eta_r = 0, f_r = 0;
    /// Per pair of materials; k_n_pp, k_n_pw, kappa, mu_pp, mu_pw, zeta_n and mu_r above are
    /// those of the default materials' pairs (0, 0) and (0, 1).
    PairTable pairs;
    /// hertz + mindlin (hertz.h): the default pairs' effective moduli, Pa (k_n_*, kappa stay 0: the
    /// springs grow with the overlap), and the time step's impact speed.
    double e_star_pp = 0, e_star_pw = 0, g_star_pp = 0, g_star_pw = 0;
    double impact_velocity_m_s = 0;
};

/// One numeric key of [contact], declared once: the scenario reader, the validation of
/// resolveContactLaw, the summary.json echo and the key table of the documentation all read it.
/// The default is the member's initial value in ContactLawDef.
struct ContactParameter {
    const char* key;      ///< TOML key in [contact]
    const char* unit;     ///< unit of the member and of the file's value: "" (a plain number), "Pa", "deg"
    double lo, hi;        ///< allowed range, inclusive, in `unit`
    const char* allowed;  ///< the range as a person reads it
    const char* used_by;  ///< the sub-model that reads it ("normal = hooke"), or "" for every law
    const char* doc;
    double ContactLawDef::*value = nullptr;
    std::optional<double> ContactLawDef::*optional = nullptr; ///< absent has a meaning (see doc)
};

/// One sub-model slot of [contact]: its key and the names of the sub-models it accepts.
struct ContactChoice {
    const char* key;
    std::string ContactLawDef::*value;
    const std::vector<std::string>& (*names)();
    const char* doc;
};

const std::vector<ContactParameter>& contactParameters();
const std::vector<ContactChoice>& contactChoices();

/// Names accepted by each slot, in registry order (for messages and `orehold check`).
const std::vector<std::string>& normalModelNames();
const std::vector<std::string>& dampingModelNames();
const std::vector<std::string>& tangentialModelNames();
const std::vector<std::string>& slipResetNames();
const std::vector<std::string>& rollingModelNames();

/// Validates the definition (throws InputError naming the key and its allowed range) and
/// derives stiffnesses from the materials.
ContactLaw resolveContactLaw(const ContactLawDef& def, const MaterialDef& particle,
                             const WallMaterialDef& wall);
/// The same for a list of materials (materialList: the defaults first) and the pairs given
/// explicitly: every pair's numbers by the mixing rules of contact_law/mixing.h.
ContactLaw resolveContactLawWithMaterials(const ContactLawDef& def, const std::vector<NamedMaterial>& materials,
                                          const std::vector<MaterialPairDef>& pairs);

} // namespace oh
