// The GI method registry: one line per gi.method value (config.h, GiMethodInfo). Everything that
// lists or picks methods reads this table: config validation, --help, `lpv methods --json` (the
// toolkit's sweeps and its tests), the renderer and the stats JSON.
#include "config/config.h"
#include "renderer/light_setup.h"
#include "renderer/lpv_gi.h"
#include "renderer/lpv_screen_space_gi.h"
#include "renderer/screen_space_gi.h"
#include "renderer/vpl_gather_gi.h"

namespace lpv {

const std::vector<GiMethodInfo>& giMethods() {
    using O = GiOcclusion;
    static const std::vector<GiMethodInfo> methods = {
        {"none", {}, "direct light only", nullptr},
        {"ambient", {.ambient = true}, "the SH ambient light (ambient.*; none unless ambient.enabled)", createScreenSpaceGi, planScreenSpaceGiMemory},
        {"ssao", {.ambient = true, .occlusion = O::Ssao}, "the ambient light with screen-space ambient occlusion (ssdo.*)",
         createScreenSpaceGi, planScreenSpaceGiMemory},
        {"hbao", {.ambient = true, .occlusion = O::Hbao},
         "the ambient light with horizon-based ambient occlusion (hbao.*, ssdo.radius; docs/SSDO.md)", createScreenSpaceGi, planScreenSpaceGiMemory},
        {"ssdo", {.ambient = true, .occlusion = O::Ssdo},
         "the ambient light with screen-space directional occlusion and its one-bounce term (ssdo.*, docs/SSDO.md)",
         createScreenSpaceGi, planScreenSpaceGiMemory},
        {"lpv", {.lpv = true}, "the cascaded light propagation volume (lpv.*, docs/LPV.md)", createLpvGi, planLpvGiMemory},
        {"lpv+ssao", {.lpv = true, .ambient = true, .occlusion = O::Ssao}, "the LPV and the ambient light, times SSAO",
         createLpvScreenSpaceGi, planLpvScreenSpaceGiMemory},
        {"lpv+hbao", {.lpv = true, .ambient = true, .occlusion = O::Hbao}, "the LPV and the ambient light, times HBAO",
         createLpvScreenSpaceGi, planLpvScreenSpaceGiMemory},
        {"lpv+ssdo", {.lpv = true, .ambient = true, .occlusion = O::Ssdo},
         "the LPV gathered per SSDO sample, the ambient light and the SSDO bounce", createLpvScreenSpaceGi, planLpvScreenSpaceGiMemory},
        {"lpv+ssdo+bentcone", {.lpv = true, .ambient = true, .occlusion = O::Ssdo, .bentCone = true},
         "lpv+ssdo with the LPV and the ambient light looked up through the bent cone", createLpvScreenSpaceGi, planLpvScreenSpaceGiMemory},
        {"vpl_gather", {.vplGather = true},
         "every VPL to every pixel: the exact transport of the LPV's VPLs, seconds per frame (docs/VPL_GATHER.md)",
         createVplGatherGi, planVplGatherGiMemory},
        {"radiance_hints", {.lpv = true, .radianceHints = true},
         "the LPV's grid gathered at its cell centres, no propagation (radiance_hints.*, docs/RADIANCE_HINTS.md)",
         createLpvGi, planLpvGiMemory},
    };
    return methods;
}

uint32_t giViewCount(const Scene& scene) { return countRsmLayers(scene); }

}  // namespace lpv
