#pragma once
// The perforated screen deck (issue 4's core/screen/deck_geometry.hpp) as triangles: top and bottom faces
// with the apertures left open, and the aperture walls. Built only where that header exists
// (SIEVELAB_RENDER_HAS_DECK); without it scenes draw without their decks.
#if __has_include("core/screen/deck_geometry.hpp")
#define SIEVELAB_RENDER_HAS_DECK 1
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/screen/deck_geometry.hpp"
#include "render/camera.hpp"
#include "render/draw_list.hpp"

namespace sievelab::render {

// The deck between a = a_lo and a = a_hi across (the pattern repeats across), moved by `offset` (m).
void add_deck(std::vector<Vertex>& out, const DeckGeometry& g, double a_lo, double a_hi, const Vec3d& offset,
              const Rgb& color);

// A [deck.<name>] table of a resolved scene (origin, inclination_deg, length, thickness, aperture, bar)
// as DeckGeometry; InputError naming the deck for a missing or malformed key.
DeckGeometry deck_from_json(const std::string& name, const nlohmann::json& deck);

// Its vibration at time t: amplitude_along sin(2 pi f (t - start)) along the deck plus amplitude_normal
// sin(2 pi f (t - start) + phase) normal to it (amplitude sets both), from `start` on.
Vec3d deck_offset(const DeckGeometry& g, const nlohmann::json& deck, double t);

}  // namespace sievelab::render
#endif
