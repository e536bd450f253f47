// A train's response by superposition (train_response.hpp).
#include "tbeam/analytic/train_response.hpp"

#include <complex>

namespace tbeam::analytic {

TrainSolution::TrainSolution(const Model& model, const MovingLoad& load, const LoadTrain& train,
                             Formulation formulation)
    : one_(model, load, formulation), train_(train) {}

ResponsePoint TrainSolution::at(double x1) const {
  if (train_.single()) return one_.at(x1);
  ResponsePoint sum;
  sum.x1 = x1;
  for (const auto& l : train_.loads) {
    const ResponsePoint p = one_.at(x1 - l.offset);
    const cplx c = l.scale * std::polar(1.0, l.phase);  // s_i e^{iφ_i}
    sum.Phi += c * p.Phi;
    sum.Psi += c * p.Psi;
    sum.M += c * p.M;
    sum.V += c * p.V;
  }
  return sum;
}

std::vector<ResponsePoint> TrainSolution::sample(const std::vector<double>& x1) const {
  if (train_.single()) return one_.sample(x1);
  std::vector<ResponsePoint> out;
  out.reserve(x1.size());
  for (double x : x1) out.push_back(at(x));
  return out;
}

}  // namespace tbeam::analytic
