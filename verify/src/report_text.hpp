// verify/src/report_text.hpp — what the verify reports (report.cpp: JSON,
// table, Markdown; report_junit.cpp: JUnit) say alike: the settings a
// verdict was reached under, and each quantity's standing. Private to verify.
#pragma once

#include <string>

#include "tbeam/verify/verification.hpp"

namespace tbeam::verify::detail {

/// "compare.tol_Phi = 0.05 (default 0.01); …", or "" under the defaults.
std::string changed_settings_text(const VerifyRun& r);

/// " under non-default gate settings (…)", or "" under the defaults: a
/// verdict says what it was reached under.
std::string settings_note(const VerifyRun& r);

/// Quantity k left out by compare.quantities (never judged, whatever the source gives).
bool left_out(const VerifyRun& r, int k);

/// "left out by compare.quantities = \"Phi\"".
std::string left_out_text(const VerifyRun& r);

/// Quantity k has a verdict of its own: judged, and the run not refused as a whole.
bool has_own_verdict(const VerifyRun& r, int k);

}  // namespace tbeam::verify::detail
