#pragma once
// Colours: one per body region (the same on every frame), a colour map for belt force and beam
// stress, and the translucent tints of surfaces.
#include "render/image.h"
#include "sim/core/snapshot.h"

namespace render {

inline constexpr Rgba kBackground{255, 255, 255, 255};  // white, like SOM-TA's plotter paper
inline constexpr Rgba kGridColour{206, 212, 222, 255};
inline constexpr Rgba kInk{20, 20, 28, 255};           // text
inline constexpr Rgba kJointColour{40, 40, 48, 255};
inline constexpr Rgba kArrowColour{200, 30, 160, 255};
inline constexpr Rgba kRuptureColour{60, 20, 20, 255};       // a ruptured beam: near black, off the colour map
inline constexpr Rgba kUnratedBeamColour{160, 160, 160, 255};  // stress / Fty without an Fty: grey
inline constexpr Rgba kRuptureInk{190, 20, 20, 255};           // the frames' notice of a rupture
// A gas bag: translucent nylon gold, so the occupant inside it shows through (drawn both faces).
inline constexpr Rgba kAirbagColour{225, 170, 40, 80};

Rgba region_colour(sim::BodyRegion region);
const char* region_name(sim::BodyRegion region);

// t in [0, 1] (clamped) -> blue, cyan, green, yellow, red: the usual FE post-processor scale.
Rgba colour_map(double t);

// Translucent fill of a surface kind, tinted towards orange as it is deflected (full tint at
// 50 mm, a deep cushion stroke).
Rgba surface_colour(sim::SurfaceKind kind, double deflection);
Rgba mesh_colour();

}  // namespace render
