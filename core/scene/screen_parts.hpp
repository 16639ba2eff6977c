#pragma once
// The screen parts of a scene file (chapters 4–6): [deck.*], [feed.*] and [screen].
#include "core/scene/toml_fields.hpp"

namespace sievelab::scene_detail {

void read_decks(const Table& root, SceneSpec& s);
void read_feeds(const Table& root, SceneSpec& s);
// [screen] (required when there are decks), after the decks and feeds: layers, window, judgement.
void read_screen(const Table& root, SceneSpec& s);

}  // namespace sievelab::scene_detail
