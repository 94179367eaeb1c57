#include "bpm/laws.hpp"

namespace bpm {

LinearBondedLaw::Params LinearBondedLaw::Params::from_json(const json& j) {
  return {require_positive(j, "kn_N_per_m"), require_number(j, "ks_N_per_m", 0.0),
          require_number(j, "friction", 0.0), require_number(j, "bond_normal_strength_N", 0.0),
          require_number(j, "bond_shear_strength_N", 0.0)};
}

JointBilinearLaw::Params JointBilinearLaw::Params::from_json(const json& j) {
  return {require_positive(j, "kn_N_per_m"), require_number(j, "ks_N_per_m", 0.0),
          require_positive(j, "d_ki", 1.0),  require_positive(j, "d_kf", 1.0),
          require_number(j, "d_radius", 0.0), require_number(j, "friction", 0.0)};
}

const std::array<LawEntry, 2> kLawTable = {{
    {"linear_bonded", [](const json& j) -> ContactLaw {
       return LinearBondedLaw{LinearBondedLaw::Params::from_json(j)};
     }},
    {"joint_bilinear", [](const json& j) -> ContactLaw {
       return JointBilinearLaw{JointBilinearLaw::Params::from_json(j)};
     }},
}};

ContactLaw make_law(const std::string& name, const json& params) {
  for (const auto& e : kLawTable)
    if (name == e.name) return e.from_json(params);
  throw InputError("unknown contact law '" + name + "' (known: linear_bonded, joint_bilinear)");
}

std::string law_name(const ContactLaw& law) { return kLawTable[law.index()].name; }

json law_to_json(const ContactLaw& law) {
  if (const auto* l = std::get_if<LinearBondedLaw>(&law))
    return {{"law", "linear_bonded"},         {"kn_N_per_m", l->p.kn},
            {"ks_N_per_m", l->p.ks},          {"friction", l->p.friction},
            {"bond_normal_strength_N", l->p.bond_normal_strength},
            {"bond_shear_strength_N", l->p.bond_shear_strength}};
  const auto& jl = std::get<JointBilinearLaw>(law);
  return {{"law", "joint_bilinear"}, {"kn_N_per_m", jl.p.kn}, {"ks_N_per_m", jl.p.ks},
          {"d_ki", jl.p.d_ki},       {"d_kf", jl.p.d_kf},     {"d_radius", jl.p.d_radius},
          {"friction", jl.p.friction}};
}

}  // namespace bpm
