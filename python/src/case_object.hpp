// python/src/case_object.hpp — what tbeam.Case holds: the resolved case.
#pragma once

#include "tbeam/verify/resolved_case.hpp"

namespace tbeam::python {

struct Case {
  verify::ResolvedCase rc;
};

}  // namespace tbeam::python
