// The interactive app's settings panel: one control per configuration key, built from the key
// table (config.h, configKeyInfos: type, range, allowed values, help as the tooltip), grouped
// by the key's prefix. No key is listed here by hand, so a new key appears in the app, --help
// and `lpv methods --json` at once.
#pragma once

#include <string>

#include "config/config.h"

namespace lpv {

// Draws the panel into the current ImGui window over `editing` (the settings as shown). Returns true when a change is ready to
// apply: Frame keys while they are dragged, wider keys once the control is released, so that
// dragging lpv.cells does not rebuild the volumes at every step. Run keys (lpv render only) are
// not shown. `error`: the last change's error, shown in red until the next change.
bool drawSettingsPanel(Config& editing, const std::string& error);

}  // namespace lpv
