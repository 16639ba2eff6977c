#pragma once
// The files of a run directory, written atomically (a killed run leaves none half-written):
//   summary.json            results, parameters, version, backend, wall time (written when the run ends)
//   snapshots/snap_<step>.h5  HDF5 snapshots in the H5MD layout, one file per frame
//   snapshots.xmf           the XDMF sidecar over all frames (ParaView opens it)
//   observers.csv           time series: t, particles, kinetic energy, removed, passed
//   removed.csv             every particle a sink took out (time, tag, class, sink, position, velocity)
//   percolation_passes.csv  percolation scenes: every fine that passed (entry and exit times, v_p,i)
//   percolation_dispersion.csv  the points of the Er fit (Eq. 3.7): r, ln(N0/(N0 − N)), r²
//   screen_flows.csv        screen scenes: cumulative I, O, P and hold-up per sample, layer, segment, class
//   screen_holdup.csv       screen scenes: particles on the decks, fed and products per sample and class
//   checkpoint.svl          the state to resume from (while the run is not finished); a batch's is in its
//                           first scene's directory and holds every scene
//   batch_checkpoint.json   beside a batch's checkpoint: the run directories of its scenes, in order
//   error.json              why a run stopped with an error (the message, the time); no summary.json then
#include <string>
#include <vector>

#include "core/io/xdmf.hpp"
#include "core/simulation.hpp"

namespace sievelab {

struct RunPaths {
  std::string dir;
  std::string summary() const { return dir + "/summary.json"; }
  std::string checkpoint() const { return dir + "/checkpoint.svl"; }
  std::string batch_checkpoint_list() const { return dir + "/batch_checkpoint.json"; }
  std::string observers() const { return dir + "/observers.csv"; }
  std::string removed() const { return dir + "/removed.csv"; }
  std::string passes() const { return dir + "/percolation_passes.csv"; }
  std::string dispersion() const { return dir + "/percolation_dispersion.csv"; }
  std::string screen_flows() const { return dir + "/screen_flows.csv"; }
  std::string screen_holdup() const { return dir + "/screen_holdup.csv"; }
  std::string error() const { return dir + "/error.json"; }
  std::string xdmf() const { return dir + "/snapshots.xmf"; }
  std::string snapshots_dir() const { return dir + "/snapshots"; }
  std::string snapshot_name(long step) const;  // relative to dir
};

// Writes snapshots/snap_<step>.h5 of particles `h` (a scene's, at `step` and `time`) and returns its XDMF entry.
XdmfFrame write_snapshot(const RunPaths& paths, const HostSnapshot& h, const Box& box, long step, double time,
                         const std::string& scene_name);

}  // namespace sievelab
