#include <cstdio>

#include <yieldtrack/model/number_text.h>
#include <yieldtrack/tracker/certificate_coverage.h>

namespace yieldtrack {
namespace {}  // namespace

std::string certificate_coverage_text(const CertificateCoverage& coverage) {
  std::string out;
  for (const std::string& p : coverage.not_covered) out += (out.empty() ? "" : ", ") + p;
  return out;
}

CertificateCoverage certificate_coverage(const Scenario& s) {
  CertificateCoverage c;
  const MeasurementOptions& sensor = s.simulation.measurement;
  if (s.controller.is_open_loop()) c.not_covered.push_back("open loop");
  if (s.controller.sample_period > 0)
    c.not_covered.push_back("sampled data (T = " + significant(s.controller.sample_period, 4) +
                            ")");
  if (sensor.noisy()) c.not_covered.push_back("measured with noise");
  if (sensor.delay > 0)
    c.not_covered.push_back("measured late (delay " + significant(sensor.delay, 4) + ")");
  if (s.simulation.actuator.active())
    c.not_covered.push_back("slew-limited (" + significant(s.simulation.actuator.slew, 4) + ")");
  c.covers_run = c.not_covered.empty();
  return c;
}

std::string certificate_summary(const Certificate& c, const CertificateCoverage& coverage) {
  std::string text = certificate_summary(c);
  if (coverage.covers_run) return text;
  const std::string scope = " (feedback law on this reference; this run is " +
                            certificate_coverage_text(coverage) + ", not covered)";
  const std::string head = "certificate";
  if (text.compare(0, head.size(), head) != 0) return head + scope + ": " + text;
  return text.insert(head.size(), scope);
}

}  // namespace yieldtrack
