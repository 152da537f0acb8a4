#include "ethoarena/wan/impairment.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

namespace ethoarena::wan {
namespace {

std::optional<double> number(const std::string& text) {
  double v = 0.0;
  const char* const end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || ptr != end || text.empty() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<Nanos> duration(const std::string& text) {
  static constexpr std::pair<const char*, double> kUnits[] = {
      {"ns", 1.0}, {"us", 1e3}, {"ms", 1e6}, {"s", 1e9}};
  for (const auto& [unit, scale] : kUnits) {
    const std::string u(unit);
    if (text.size() > u.size() && text.compare(text.size() - u.size(), u.size(), u) == 0) {
      const auto v = number(text.substr(0, text.size() - u.size()));
      // At most an hour: a test bed, not a store.
      if (!v || *v < 0.0 || *v * scale > 3600e9) return std::nullopt;
      return Nanos(static_cast<std::int64_t>(std::llround(*v * scale)));
    }
  }
  return std::nullopt;
}

std::optional<double> probability(const std::string& text) {
  const bool percent = !text.empty() && text.back() == '%';
  const auto v = number(percent ? text.substr(0, text.size() - 1) : text);
  if (!v) return std::nullopt;
  const double p = percent ? *v / 100.0 : *v;
  if (p < 0.0 || p > 1.0) return std::nullopt;
  return p;
}

std::string ms(Nanos n) {
  std::ostringstream out;
  out << static_cast<double>(n.count()) / 1e6 << "ms";
  return out.str();
}

}  // namespace

ParsedImpairment parse_impairment(const std::string& text, Impairment base) {
  if (text.size() > 4096) return {std::nullopt, "impairment text longer than 4096 characters"};
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    if (item.empty()) continue;
    const auto eq = item.find('=');
    if (eq == std::string::npos) return {std::nullopt, "expected NAME=VALUE, got '" + item + "'"};
    const std::string name = item.substr(0, eq);
    const std::string value = item.substr(eq + 1);
    if (name == "delay" || name == "jitter" || name == "duplicate_gap") {
      const auto d = duration(value);
      if (!d)
        return {
            std::nullopt,
            name + " must be a duration 0..1h with a unit (ns, us, ms, s), got '" + value + "'"};
      (name == "delay" ? base.delay : name == "jitter" ? base.jitter : base.duplicate_gap) = *d;
    } else if (name == "loss" || name == "reorder" || name == "duplicate") {
      const auto p = probability(value);
      if (!p)
        return {std::nullopt,
                name + " must be a probability 0..1 or a percentage 0..100%, got '" + value + "'"};
      (name == "loss" ? base.loss : name == "reorder" ? base.reorder : base.duplicate) = *p;
    } else {
      return {std::nullopt,
              "unknown impairment '" + name +
                  "' (known: delay, jitter, loss, reorder, duplicate, duplicate_gap)"};
    }
  }
  return {base, {}};
}

std::string to_string(const Impairment& i) {
  std::ostringstream out;
  out << "delay=" << ms(i.delay) << ",jitter=" << ms(i.jitter) << ",loss=" << i.loss
      << ",reorder=" << i.reorder << ",duplicate=" << i.duplicate
      << ",duplicate_gap=" << ms(i.duplicate_gap);
  return out.str();
}

ImpairedDirection::ImpairedDirection(Impairment impairment, std::uint64_t seed)
    : impairment_(impairment), rng_(seed) {}

bool ImpairedDirection::chance(double p) {
  // Always draw, so the sequence of decisions does not depend on which probabilities are zero.
  const double u = std::uniform_real_distribution<double>(0.0, 1.0)(rng_);
  return u < p;
}

std::vector<Nanos> ImpairedDirection::offer(Nanos arrival) {
  ++counters_.received;
  const bool lost = chance(impairment_.loss);
  const bool reorder = chance(impairment_.reorder);
  const bool duplicate = chance(impairment_.duplicate);
  const double u = std::uniform_real_distribution<double>(-1.0, 1.0)(rng_);
  if (cut_) {
    ++counters_.cut;
    return {};
  }
  if (lost) {
    ++counters_.lost;
    return {};
  }
  const auto jitter = Nanos(
      static_cast<std::int64_t>(std::llround(u * static_cast<double>(impairment_.jitter.count()))));
  Nanos release = std::max(arrival, arrival + impairment_.delay + jitter);
  if (!reorder) {
    release = std::max(release, last_release_);
    last_release_ = release;
  }
  if (release < max_release_) ++counters_.reordered;
  max_release_ = std::max(max_release_, release);
  std::vector<Nanos> out{release};
  if (duplicate) {
    ++counters_.duplicated;
    out.push_back(release + impairment_.duplicate_gap);
    max_release_ = std::max(max_release_, out.back());
    if (!reorder) last_release_ = out.back();
  }
  counters_.sent += out.size();
  return out;
}

}  // namespace ethoarena::wan
