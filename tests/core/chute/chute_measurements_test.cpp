/** @file
 * @brief The chute experiment's measurement types on their own: the
 *  acceleration fit (exact on a linear series), the steady-state search's
 *  state through a checkpoint stream, the measurement window's error bars
 *  from batch means (closed form) and its format-5 samples (no v_xb_layer
 *  series: its errors unknown).
 */
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>

#include "core/chute/chute_measurements.hpp"
#include "core/io/binary_stream.hpp"

namespace dem {
namespace {

TEST(ChuteMeasurements, AccelerationFitIsExactOnALinearSeriesAndKeepsToItsWindow) {
  std::vector<TimeseriesRow> rows;
  for (int k = 0; k <= 20; ++k) {
    TimeseriesRow r;
    r.time = 0.1 * k;
    // 2 + 3 t inside [0.5, 1.5]; wild outside, which the fit must ignore.
    r.mean_vx = r.time >= 0.5 - 1e-9 && r.time <= 1.5 + 1e-9 ? 2.0 + 3.0 * r.time : 1e3 * (k % 3);
    rows.push_back(r);
  }
  EXPECT_NEAR(streamwise_acceleration(rows, 0.5, 1.5), 3.0, 1e-12);
  EXPECT_TRUE(std::isnan(streamwise_acceleration(rows, 0.5, 0.65)));  // two rows: no fit
}

TEST(ChuteMeasurements, SteadyStateSearchRoundTripsThroughTheStream) {
  SteadyStateSearch s;
  for (int k = 0; k < 5; ++k) {
    TimeseriesRow r;
    r.time = k, r.energy_ratio = 0.5 * k, r.flow_rate = 7.0 - k;
    s.push(r);
  }
  s.judge(0.0, 2.0, 0.05, 1e-6, true);
  ByteWriter out;
  SteadyStateSearch::serialize(std::as_const(s), out);
  ByteReader in(out.bytes(), "test");
  SteadyStateSearch back;
  SteadyStateSearch::serialize(back, in);
  EXPECT_TRUE(in.at_end());
  EXPECT_EQ(back.t, s.t);
  EXPECT_EQ(back.e, s.e);
  EXPECT_EQ(back.q, s.q);
  EXPECT_EQ(back.verdict.state, s.verdict.state);
  EXPECT_EQ(back.verdict.energy_change, s.verdict.energy_change);
}

/** The samples' part of a window as a checkpoint of `version` holds it:
 *  eight samples, v_xb alternating 1 and 3, v_xs 10, v_xb_layer 2 (from 6 on). */
std::string window_samples(std::uint32_t version) {
  ByteWriter w;
  w.put(8.0 * 0.25), w.put(8.0 * 0.5), w.put(8.0 * 1.0);  // sums of flow rate, order, trapped
  w.put<std::int64_t>(8);
  w.put(0.2);  // the first sample's kinetic energy
  std::vector<double> vxb, vxs(8, 10.0), layer(8, 2.0);
  for (int k = 0; k < 8; ++k) vxb.push_back(k % 2 ? 3.0 : 1.0);
  w.put_vector(vxb);
  w.put_vector(vxs);
  if (version >= 6) w.put_vector(layer);
  return w.bytes();
}

TEST(ChuteMeasurements, WindowErrorsAreBatchMeansPropagatedToTheRatio) {
  for (const std::uint32_t version : {5u, 6u}) {
    MeasurementWindow<2> window;
    const std::string bytes = window_samples(version);  // the reader keeps a reference
    ByteReader in(bytes, "test");
    MeasurementWindow<2>::serialize_samples(window, in, version);
    EXPECT_TRUE(in.at_end());
    EXPECT_EQ(window.samples(), 8);
    EXPECT_DOUBLE_EQ(window.flow_rate(), 0.25);
    EXPECT_DOUBLE_EQ(window.order(), 0.5);
    EXPECT_DOUBLE_EQ(window.n_trapped(), 1.0);
    EXPECT_DOUBLE_EQ(window.energy_drift(0.3), 0.5);
    FlowMeasures m;
    m.v_xb = 2.0, m.v_xs = 10.0, m.ratio = 0.2, m.v_xb_layer = 2.0, m.ratio_layer = 0.2;
    const WindowErrors e = window.errors(m);
    // Eight batches of one sample: the scatter of 1, 3, ... about 2 is 1, error sqrt(8 / 7 / 8).
    EXPECT_NEAR(e.v_xb, std::sqrt(1.0 / 7.0), 1e-14);
    EXPECT_EQ(e.v_xs, 0.0);
    EXPECT_NEAR(e.ratio, 0.2 * std::sqrt(1.0 / 7.0) / 2.0, 1e-14);
    if (version >= 6) {
      EXPECT_EQ(e.v_xb_layer, 0.0);
      EXPECT_EQ(e.ratio_layer, 0.0);
    } else {  // format 5 kept no v_xb_layer series
      EXPECT_TRUE(std::isnan(e.v_xb_layer));
      EXPECT_TRUE(std::isnan(e.ratio_layer));
    }
    window.discard();
    EXPECT_EQ(window.samples(), 0);
    EXPECT_TRUE(window.accumulator().empty());
  }
}

}  // namespace
}  // namespace dem
