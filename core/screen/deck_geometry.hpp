#pragma once
// The perforated screen deck, analytically (chapter 4.2.1.2: a plate 600 x 26 x 2 mm with 3.5 x 3.5 mm
// square apertures 3.0 mm apart; chapter 5.2.2: 3.5 x 1.75 mm in the bottom layer). No triangle mesh:
// a point is located in the aperture pattern by two floor() calls. Kokkos-free, so that the renderer and
// the analyses use the same geometry as the contact kernel (kokkos_kernels/walls.hpp).
//
// Local frame of a deck, right-handed:
//   a  across the deck, along world +x (the periodic axis of the screen scenes)
//   s  along the deck from the feed end (s = 0) to the discharge end (s = length); e_s = (0, cos θ, −sin θ),
//      so the deck runs towards +y and descends at the inclination θ
//   h  normal to the deck, e_n = (0, sin θ, cos θ); the top face is h = 0, the bottom face h = −thickness
// `origin` is the world point (a, s, h) = (0, 0, 0). The plate is unbounded across (a): its pattern repeats
// with the across pitch, which must divide a periodic domain's width.
//
// Apertures: `aperture_a` across by `aperture_s` along, `bar` of solid between neighbours in both directions.
// Across, bars are centred at a = k·pitch_a (holes [bar/2, bar/2 + aperture_a] + k·pitch_a). Along, `rows`
// holes with pitch_s, the pattern centred on the deck so that both ends keep at least one bar of solid.
#include <cmath>

#if __has_include(<Kokkos_Macros.hpp>)
#include <Kokkos_Macros.hpp>
#define SIEVELAB_DECK_FUNCTION KOKKOS_INLINE_FUNCTION
#else
#define SIEVELAB_DECK_FUNCTION inline
#endif

namespace sievelab {

struct DeckGeometry {
  double origin[3] = {0, 0, 0};     // m, world position of the top face at the feed end, a = 0
  double cos_t = 1, sin_t = 0;      // inclination θ (rotation about +x)
  double length = 0, thickness = 0; // m
  double aperture_a = 0, aperture_s = 0, bar = 0;  // m
  double first_s = 0;  // s of the upstream edge of the first row of apertures
  int rows = 0;        // rows of apertures along s

  SIEVELAB_DECK_FUNCTION double pitch_a() const { return aperture_a + bar; }
  SIEVELAB_DECK_FUNCTION double pitch_s() const { return aperture_s + bar; }

  // World offset d (from the origin) to local (a, s, h) and back.
  SIEVELAB_DECK_FUNCTION void to_local(double dx, double dy, double dz, double& a, double& s, double& h) const {
    a = dx;
    s = dy * cos_t - dz * sin_t;
    h = dy * sin_t + dz * cos_t;
  }
  SIEVELAB_DECK_FUNCTION void to_world(double a, double s, double h, double& dx, double& dy, double& dz) const {
    dx = a;
    dy = s * cos_t + h * sin_t;
    dz = -s * sin_t + h * cos_t;
  }

  // Whether (a, s) lies in an aperture (open rectangle); if so, the aperture's lower corners.
  SIEVELAB_DECK_FUNCTION bool aperture_at(double a, double s, double& a_lo, double& s_lo) const {
    if (rows <= 0) return false;
    const double ps = pitch_s();
    const double js = floor((s - first_s) / ps);
    if (js < 0 || js >= rows) return false;
    s_lo = first_s + js * ps;
    if (!(s > s_lo && s < s_lo + aperture_s)) return false;
    const double pa = pitch_a();
    a_lo = 0.5 * bar + floor((a - 0.5 * bar) / pa) * pa;
    return a > a_lo && a < a_lo + aperture_a;
  }
};

// The along-deck layout of `length`: as many rows as fit with at least one bar of solid at each end,
// centred. Returns the number of rows (0 when not even one fits) and sets first_s.
inline int layout_rows(double length, double aperture_s, double bar, double& first_s) {
  const double pitch = aperture_s + bar;
  const double usable = length - 2.0 * bar;  // solid margins at both ends
  const int rows = usable >= aperture_s ? static_cast<int>(std::floor((usable - aperture_s) / pitch + 1e-12)) + 1 : 0;
  first_s = rows > 0 ? 0.5 * (length - (rows * pitch - bar)) : 0.0;
  return rows;
}

// A deck from its dimensions (m) and inclination (rad), with the along-deck layout of layout_rows.
inline DeckGeometry make_deck_geometry(const double origin[3], double inclination, double length, double thickness,
                                       double aperture_a, double aperture_s, double bar) {
  DeckGeometry g;
  for (int i = 0; i < 3; ++i) g.origin[i] = origin[i];
  g.cos_t = std::cos(inclination);
  g.sin_t = std::sin(inclination);
  g.length = length;
  g.thickness = thickness;
  g.aperture_a = aperture_a;
  g.aperture_s = aperture_s;
  g.bar = bar;
  g.rows = layout_rows(length, aperture_s, bar, g.first_s);
  return g;
}

}  // namespace sievelab
