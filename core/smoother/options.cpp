#include "core/smoother/options.h"

#include <algorithm>

namespace meshsmooth {

const char* method_name(SmoothMethod m) {
  switch (m) {
    case SmoothMethod::Sso:
      return "sso";
    case SmoothMethod::Getme:
      return "getme";
    case SmoothMethod::SmartLaplace:
      return "smart-laplace";
    case SmoothMethod::Laplace:
      return "laplace";
  }
  return "?";
}
const char* variant_name(SsoVariant v) {
  return v == SsoVariant::Paper ? "paper" : "default";
}
const char* boundary_name(BoundaryMode b) {
  return b == BoundaryMode::Slide ? "slide" : "fixed";
}

const char* cycle_device_name(CycleDevice d) {
  switch (d) {
    case CycleDevice::Cpu:
      return "cpu";
    case CycleDevice::Cuda:
      return "cuda";
    case CycleDevice::Auto:
      return "auto";
  }
  return "?";
}

bool parse_method(const std::string& s, SmoothMethod* out) {
  for (SmoothMethod m :
       {SmoothMethod::Sso, SmoothMethod::Getme, SmoothMethod::SmartLaplace, SmoothMethod::Laplace})
    if (s == method_name(m)) return *out = m, true;
  return false;
}
bool parse_variant(const std::string& s, SsoVariant* out) {
  for (SsoVariant v : {SsoVariant::Default, SsoVariant::Paper})
    if (s == variant_name(v)) return *out = v, true;
  return false;
}
bool parse_boundary(const std::string& s, BoundaryMode* out) {
  for (BoundaryMode b : {BoundaryMode::Fixed, BoundaryMode::Slide})
    if (s == boundary_name(b)) return *out = b, true;
  return false;
}
bool parse_cycle_device(const std::string& s, CycleDevice* out) {
  for (CycleDevice d : {CycleDevice::Cpu, CycleDevice::Cuda, CycleDevice::Auto})
    if (s == cycle_device_name(d)) return *out = d, true;
  return false;
}
bool parse_weight_mode(const std::string& s, WeightMode* out) {
  for (WeightMode w : {WeightMode::QualityGain, WeightMode::Equal, WeightMode::OneMinusQ})
    if (s == weight_mode_name(w)) return *out = w, true;
  return false;
}

SmoothOptions effective_options(const SmoothOptions& options) {
  SmoothOptions eff = options;
  SsoOptions& sso = eff.sso;
  if (sso.lambda_metric == Metric::Auto) sso.lambda_metric = eff.metric;
  if (!(sso.stretch > 0)) sso.stretch = sso.variant == SsoVariant::Paper ? 1.0 : 2.0;
  if (eff.method == SmoothMethod::Sso && sso.variant == SsoVariant::Paper) {
    sso.weights = WeightMode::QualityGain;
    sso.lambda_metric = eff.metric;
    eff.guard.enabled = false;
    eff.passes.finish = false;
    eff.passes.polish = false;
  }
  if (eff.method != SmoothMethod::Sso) eff.passes.polish = false;
  if (eff.method == SmoothMethod::Laplace || eff.method == SmoothMethod::SmartLaplace)
    eff.passes.finish = false;
  // GETMe's authors stop the simultaneous stage once the mean gains less than 1e-4 per cycle.
  if (eff.method == SmoothMethod::Getme && eff.stop.tol > 0)
    eff.stop.tol = std::max(eff.stop.tol, 1e-4);
  return eff;
}

SsoCycleParams sso_cycle_params(const SmoothOptions& effective) {
  SsoCycleParams p;
  p.metric = effective.metric;
  p.lambda_metric = effective.sso.lambda_metric;
  p.stretch = effective.sso.stretch;
  p.weights = effective.sso.weights;
  p.eta = effective.sso.eta;
  p.gain_floor = effective.sso.gain_floor;
  return p;
}

}  // namespace meshsmooth
