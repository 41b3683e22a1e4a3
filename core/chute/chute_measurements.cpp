#include "core/chute/chute_measurements.hpp"

#include <cmath>

#include "core/chute/batch_means.hpp"

namespace dem {

double streamwise_acceleration(const std::vector<TimeseriesRow>& rows, double t0, double t1) {
  double st = 0.0, sv = 0.0, stt = 0.0, stv = 0.0, n = 0.0;
  for (const auto& r : rows)
    if (r.time >= t0 - 1e-12 && r.time <= t1 + 1e-12)
      st += r.time, sv += r.mean_vx, stt += r.time * r.time, stv += r.time * r.mean_vx, n += 1.0;
  if (n >= 3.0 && n * stt - st * st > 0.0) return (n * stv - st * sv) / (n * stt - st * st);
  return std::numeric_limits<double>::quiet_NaN();
}

template <int Dim>
void MeasurementWindow<Dim>::discard() {
  acc_ = ProfileAccumulator<Dim>();
  q_ = order_ = trapped_ = 0.0;
  n_ = 0;
  vxb_.clear();
  vxs_.clear();
  vxb_layer_.clear();
}

template <int Dim>
void MeasurementWindow<Dim>::add(const Simulation<Dim>& sim, const std::vector<double>& order, double dp,
                                 TimeseriesRow& row) {
  acc_.add(sim, order);
  ProfileAccumulator<Dim> one = acc_.same_grid();  // the sample's own profile
  one.add(sim, order);
  const FlowMeasures m = measure_profile(one.profile(dp), dp);
  vxb_.push_back(m.v_xb);
  vxs_.push_back(m.v_xs);
  vxb_layer_.push_back(m.v_xb_layer);
  row.v_xb = m.v_xb, row.v_xs = m.v_xs;
  q_ += row.flow_rate, order_ += row.order, trapped_ += row.n_trapped;
  if (n_ == 0) e_first_ = row.energy_ratio;
  ++n_;
}

template <int Dim>
WindowErrors MeasurementWindow<Dim>::errors(const FlowMeasures& m) const {
  // The ratio's error by propagation (v_xb = 0: the error of v_xb over v_xs).
  auto ratio_error = [](double ratio, double vb, double vb_error, double vs, double vs_error) {
    if (vs == 0.0) return std::numeric_limits<double>::quiet_NaN();
    if (vb == 0.0) return vb_error / std::abs(vs);
    return std::abs(ratio) * std::hypot(vb_error / vb, vs_error / vs);
  };
  const MeanAndError b = batch_mean_error(vxb_), s = batch_mean_error(vxs_), l = batch_mean_error(vxb_layer_);
  WindowErrors e;
  e.v_xb = b.error;
  e.v_xs = s.error;
  e.v_xb_layer = l.error;
  e.ratio = ratio_error(m.ratio, m.v_xb, b.error, m.v_xs, s.error);
  e.ratio_layer = ratio_error(m.ratio_layer, m.v_xb_layer, l.error, m.v_xs, s.error);
  return e;
}

template class MeasurementWindow<2>;
template class MeasurementWindow<3>;

}  // namespace dem
