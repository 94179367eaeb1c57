// The registry's generated functions: each loops over the alternatives of
// ContactLaw at compile time, so no law is named here.
#include "bpm/core/laws.hpp"

#include <utility>

namespace bpm {

namespace {

template <std::size_t... I>
std::array<const char*, kLawCount> names(std::index_sequence<I...>) {
  return {std::variant_alternative_t<I, ContactLaw>::kName...};
}

template <std::size_t I = 0>
ContactLaw parse(const std::string& name, const json& params) {
  if constexpr (I == kLawCount) {
    std::string known;
    for (const char* n : law_names()) known += (known.empty() ? "" : ", ") + std::string(n);
    throw ParamError("unknown contact law '" + name + "' (known: " + known + ")");
  } else {
    using Law = std::variant_alternative_t<I, ContactLaw>;
    if (name == Law::kName) return Law{Law::Params::from_json(params)};
    return parse<I + 1>(name, params);
  }
}

}  // namespace

std::array<const char*, kLawCount> law_names() {
  return names(std::make_index_sequence<kLawCount>{});
}

ContactLaw make_law(const std::string& name, const json& params) { return parse(name, params); }

std::string law_name(const ContactLaw& law) {
  return std::visit([](const auto& l) { return std::string(l.kName); }, law);
}

json law_to_json(const ContactLaw& law) {
  return std::visit(
      [](const auto& l) {
        json j = l.p.to_json();
        j["law"] = l.kName;
        return j;
      },
      law);
}

StiffnessBound law_stiffness(const ContactLaw& law, double r_min) {
  return std::visit([r_min](const auto& l) { return l.stiffness(r_min); }, law);
}

bool law_uses_lanes(const ContactLaw& law) {
  return std::visit([](const auto& l) { return l.kLanePaths; }, law);
}

bool law_carries_bond(const ContactLaw& law) {
  return std::visit([](const auto& l) { return l.kCarriesBond; }, law);
}

double law_stored_energy(const ContactLaw& law, const ContactGeometry& g, const ContactHistory& h) {
  return std::visit([&](const auto& l) { return l.stored_energy(g, h); }, law);
}

}  // namespace bpm
