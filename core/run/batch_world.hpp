#pragma once
// Several scenes in one world (issue 9: many small scenes fill a GPU that one cannot). Scene k's particles
// and walls carry scene_id k, so the kernels keep them apart (kokkos_kernels/neighbor_list.hpp: a cell
// grid per scene; walls.hpp: a wall acts on its own scene), and each scene keeps its own materials block,
// sinks, observers and run directory. A scene alone is the world of one scene (scene_id 0 throughout).
//
// What the scenes of a batch must share: the domain and its periodic axes, gravity, the rotation lock,
// the observer interval and the duration. They run at the smallest time step of any of them and with the
// cut-off and skin of the largest particle: a scene whose own dt or largest radius differ runs as it
// would alone with those values (equal, bit for bit on Serial, to `sievelab run` of it with --set
// scene.dt=... and scene.skin=...).
#include <unordered_map>
#include <vector>

#include "core/run/scene_build.hpp"

namespace sievelab {

struct BatchWorld {
  SystemSpec system;                  // every scene's walls (scene_id k), materials (block k), no particles
  SimOptions options;
  std::vector<Sink> sinks;            // every scene's sinks, in scene order (scene_id k)
  std::vector<BuiltScene> built;      // each scene as built alone (its own material indices)
  std::vector<int> material_offset;   // first world material of scene k
  std::vector<int> sink_offset;       // first world sink of scene k
};

// Throws InputError naming the first scene that differs from the first in what must be shared.
BatchWorld make_batch_world(const std::vector<const SceneSpec*>& scenes);

// The tags of one scene: local tags count its own particles from 0 in the order they were added (as in a
// run of the scene alone), global tags are the world's.
class SceneTags {
 public:
  int add(int global_tag);  // the next local tag, now standing for `global_tag`
  void truncate(int n);     // forgets the local tags from n on (particles queued but never added)
  int local(int global_tag) const;  // -1 for a tag of another scene
  int next_local() const { return static_cast<int>(global_.size()); }
  const std::vector<int>& globals() const { return global_; }  // the world tag of each local tag

 private:
  std::vector<int> global_;
  std::unordered_map<int, int> local_;
};

// The particles of each scene k in `world` (ordered by tag), with local tags (tags[k]) and scene_id 0; one
// pass over the world.
std::vector<HostSnapshot> split_by_scene(const HostSnapshot& world, const std::vector<const SceneTags*>& tags);

// Appends particles about to be added (their local tags, forces zero), as the world will hold them.
void append_pending(HostSnapshot& view, const std::vector<ParticleSpec>& ps, int first_local_tag, const Box& box,
                    const MaterialTable& materials);

// Translational plus rotational kinetic energy of a view (solid spheres, I = 2/5 m r²), summed in tag order.
double kinetic_energy(const HostSnapshot& view);

}  // namespace sievelab
