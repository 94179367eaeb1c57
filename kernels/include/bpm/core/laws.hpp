// The contact-law registry. Each law is one header under bpm/laws/ (its
// Params, name, force, stored energy, stiffness bounds and lane flag; the
// interface is described in bpm/laws/contact.hpp). The variant below is the
// only list of laws: parsing, names, error messages and dispatch are all
// generated from it. To add a law, write its header and add it here.
// See docs/contact_laws.md.
#pragma once
#include <array>
#include <string>
#include <variant>

#include "bpm/laws/joint_bilinear.hpp"
#include "bpm/laws/linear_bonded.hpp"
#include "bpm/laws/parallel_bond.hpp"

namespace bpm {

using ContactLaw = std::variant<LinearBondedLaw, JointBilinearLaw, ParallelBondLaw>;

inline constexpr std::size_t kLawCount = std::variant_size_v<ContactLaw>;

// The names of the registered laws, in registry order.
std::array<const char*, kLawCount> law_names();
// The law called `name` with the parameters in `params` (extra keys are
// ignored: the law reads its own); an unknown name is an InputError that
// lists the known ones.
ContactLaw make_law(const std::string& name, const json& params);
std::string law_name(const ContactLaw& law);
// {"law": name, and the law's own keys}; make_law(j["law"], j) gives it back.
json law_to_json(const ContactLaw& law);

// Per-law properties, dispatched with std::visit.
StiffnessBound law_stiffness(const ContactLaw& law, double r_min);
bool law_uses_lanes(const ContactLaw& law);
bool law_carries_bond(const ContactLaw& law);
double law_stored_energy(const ContactLaw& law, const ContactGeometry& g, const ContactHistory& h);

}  // namespace bpm
