// The physical inputs of a case (physical_input.hpp).
#include "tbeam/core/physical_input.hpp"

#include <array>

#include "tbeam/core/model_keys.hpp"

namespace tbeam {
namespace {

/// The field through which input i is scaled, in physical_inputs' order.
/// (std::out_of_range for an index past the list).
double* field(Model& md, MovingLoad& L, std::size_t i) {
  const std::array<double*, kPhysicalInputCount> fields = {
      &md.m, &md.J, &md.E, &md.kappa, &md.ks, &md.cd, &md.N, &L.F0, &L.M0, &L.v, &L.omega};
  return fields.at(i);
}

}  // namespace

const std::vector<PhysicalInput>& physical_inputs() {
  static const std::vector<PhysicalInput> inputs = [] {
    const char* const input_keys[] = {keys::kBeamM,     keys::kBeamJ,        keys::kBeamE,
                                      keys::kBeamKappa, keys::kFoundationKs, keys::kFoundationCd,
                                      keys::kBeamN,     keys::kLoadF0,       keys::kLoadM0,
                                      keys::kLoadV,     keys::kLoadOmega};
    static_assert(std::size(input_keys) == kPhysicalInputCount);
    std::vector<PhysicalInput> list;
    for (std::size_t i = 0; i < kPhysicalInputCount; ++i)
      list.push_back({kPhysicalInputNames[i], input_keys[i]});
    return list;
  }();
  return inputs;
}

std::optional<std::size_t> physical_input_index(const std::string& name) {
  const auto& inputs = physical_inputs();
  for (std::size_t i = 0; i < inputs.size(); ++i)
    if (name == inputs[i].name) return i;
  return std::nullopt;
}

double physical_input_value(const Model& md, const MovingLoad& L, std::size_t i) {
  Model m = md;
  MovingLoad l = L;
  return *field(m, l, i);
}

void scale_physical_input(Model& md, MovingLoad& L, std::size_t i, double factor) {
  *field(md, L, i) *= factor;
}

}  // namespace tbeam
