// The contact-model policy: table inside its validated range, exact solver (with a warning naming the range)
// outside it, refusal beyond the solver's validated range. The ranges are the measured ones of bench/results.
#include <gtest/gtest.h>

#include "core/superellipse/validated_range.hpp"

namespace se = sievelab::superellipse;

TEST(ValidatedRange, PolicyFollowsTheMeasuredRanges) {
  const se::Shape thesis = se::make_shape(2.5, 2.0), blocky = se::make_shape(5.0, 2.0),
                  longish = se::make_shape(2.0, 4.0);
  EXPECT_EQ(se::choose_contact_model({thesis, thesis}, 0.02).model, se::ContactModel::fourier_table);
  EXPECT_TRUE(se::choose_contact_model({thesis, thesis}, 0.02).message.empty());
  // A coarser truncation than validated falls back too.
  EXPECT_EQ(se::choose_contact_model({thesis, thesis}, 0.05).model, se::ContactModel::exact_solver);
  const se::ContactModelDecision d = se::choose_contact_model({thesis, blocky}, 0.02);
  EXPECT_EQ(d.model, se::ContactModel::exact_solver);
  EXPECT_NE(d.message.find("eta in [1.5, 3] and aspect ratio in [1, 3]"), std::string::npos) << d.message;
  EXPECT_EQ(se::choose_contact_model({longish, longish}, 0.01).model, se::ContactModel::exact_solver);
  // b > a counts by its aspect ratio max/min as well.
  EXPECT_EQ(se::choose_contact_model({{0.5, 1.0, 2.0}, thesis}, 0.02).model, se::ContactModel::fourier_table);
  const se::ContactModelDecision r = se::choose_contact_model({se::make_shape(12.0, 2.0), thesis}, 0.02);
  EXPECT_EQ(r.model, se::ContactModel::refused);
  EXPECT_NE(r.message.find("eta in [1.2, 10] and aspect ratio in [1, 5]"), std::string::npos) << r.message;
  EXPECT_EQ(se::choose_contact_model({se::make_shape(2.0, 6.0), thesis}, 0.02).model, se::ContactModel::refused);
}

// The edge of the range holds after scaling: alpha = 3 scaled to a circumscribed radius (a/b off by rounding)
// still gets the table, and a shape just outside (alpha = 3.01) does not.
TEST(ValidatedRange, ScaledShapeAtTheEdgeIsInside) {
  const se::Shape s = se::make_shape(2.5, 3.0);
  const double f = 0.0025 / se::circumscribed_radius(s);
  const se::Shape scaled{s.a * f, s.b * f, s.eta};
  EXPECT_EQ(se::choose_contact_model({scaled, scaled}, 0.02).model, se::ContactModel::fourier_table);
  const se::Shape out = se::make_shape(2.5, 3.01);
  EXPECT_EQ(se::choose_contact_model({out, out}, 0.02).model, se::ContactModel::exact_solver);
}
