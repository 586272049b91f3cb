/// @file jpl_ephemeris.cpp  SPK (DAF) reader, type 2 Chebyshev segments (see jpl_ephemeris.hpp).
#include "satforge/bodies/jpl_ephemeris.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <utility>

#include "satforge/core/constants.hpp"
#include "satforge/core/data_directory.hpp"
#include "satforge/core/errors.hpp"

namespace satforge {

namespace {

constexpr std::size_t record_bytes = 1024;  // DAF record length
constexpr int max_coefficients = 64;        // per component; DE4xx use <= 15
constexpr int max_chain = 16;               // longest centre chain followed

struct segment {
  jpl_ephemeris::segment_info info;
  double init = 0.0;    // start of the first record's interval [TDB s]
  double intlen = 0.0;  // length of each record's interval [s]
  int rsize = 0;        // doubles per record
  int n = 0;            // number of records
  int ncoef = 0;        // Chebyshev coefficients per component
  std::vector<double> words;  // n * rsize doubles (records only)
};

std::string body_name(int id) {
  switch (id) {
    case naif_id::solar_system_barycenter: return "solar-system barycentre (0)";
    case naif_id::earth_moon_barycenter: return "Earth-Moon barycentre (3)";
    case naif_id::sun: return "Sun (10)";
    case naif_id::moon: return "Moon (301)";
    case naif_id::earth: return "Earth (399)";
    default: return "body " + std::to_string(id);
  }
}

std::string tdb_text(double tdb_seconds) {
  if (!std::isfinite(tdb_seconds)) return "non-finite TDB argument";
  // Only in error messages: the conversion cost does not matter.
  const double days = tdb_seconds / constants::seconds_per_day;
  if (std::abs(days) > 3.0e6) {
    std::ostringstream os;
    os << tdb_seconds << " s TDB past J2000";
    return os.str();
  }
  return epoch::from_julian_date(constants::jd_j2000, days, time_scale::tdb).to_iso8601(time_scale::tdb, 3);
}

double swap_double(double x) {
  std::uint64_t u;
  std::memcpy(&u, &x, 8);
  u = ((u & 0x00000000000000FFull) << 56) | ((u & 0x000000000000FF00ull) << 40) |
      ((u & 0x0000000000FF0000ull) << 24) | ((u & 0x00000000FF000000ull) << 8) |
      ((u & 0x000000FF00000000ull) >> 8) | ((u & 0x0000FF0000000000ull) >> 24) |
      ((u & 0x00FF000000000000ull) >> 40) | ((u & 0xFF00000000000000ull) >> 56);
  std::memcpy(&x, &u, 8);
  return x;
}

std::int32_t swap_int(std::int32_t x) {
  std::uint32_t u;
  std::memcpy(&u, &x, 4);
  u = ((u & 0x000000FFu) << 24) | ((u & 0x0000FF00u) << 8) | ((u & 0x00FF0000u) >> 8) | ((u & 0xFF000000u) >> 24);
  std::memcpy(&x, &u, 4);
  return x;
}

bool host_is_little_endian() {
  const std::uint16_t one = 1;
  unsigned char b;
  std::memcpy(&b, &one, 1);
  return b == 1;
}

/// Reads DAF words from an open file, in the file's byte order.
class daf_file {
 public:
  daf_file(const std::string& path) : m_path(path), m_in(path, std::ios::binary) {
    if (!m_in) throw invalid_input("jpl_ephemeris: cannot open SPK file '" + path + "'");
    m_in.seekg(0, std::ios::end);
    m_size = static_cast<std::uint64_t>(m_in.tellg());
    m_in.seekg(0);
  }
  const std::string& path() const { return m_path; }
  std::uint64_t size() const { return m_size; }
  void set_swap(bool swap) { m_swap = swap; }

  void read_bytes(std::uint64_t offset, char* out, std::size_t count) {
    if (offset + count > m_size) fail("is truncated (a read past its end at byte " + std::to_string(offset) + ")");
    m_in.seekg(static_cast<std::streamoff>(offset));
    m_in.read(out, static_cast<std::streamsize>(count));
    if (!m_in) fail("could not be read at byte " + std::to_string(offset));
  }
  /// Double words first..last, 1-based DAF addresses.
  std::vector<double> words(std::int64_t first, std::int64_t last) {
    if (first < 1 || last < first) fail("has an invalid word range " + std::to_string(first) + ".." + std::to_string(last));
    std::vector<double> w(static_cast<std::size_t>(last - first + 1));
    read_bytes(static_cast<std::uint64_t>(first - 1) * 8u, reinterpret_cast<char*>(w.data()), w.size() * 8u);
    if (m_swap)
      for (double& x : w) x = swap_double(x);
    return w;
  }
  double to_double(const char* p) const {
    double x;
    std::memcpy(&x, p, 8);
    return m_swap ? swap_double(x) : x;
  }
  std::int32_t to_int(const char* p) const {
    std::int32_t x;
    std::memcpy(&x, p, 4);
    return m_swap ? swap_int(x) : x;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw invalid_input("jpl_ephemeris: SPK file '" + m_path + "' " + what);
  }

 private:
  std::string m_path;
  std::ifstream m_in;
  std::uint64_t m_size = 0;
  bool m_swap = false;
};

}  // namespace

struct jpl_ephemeris::data {
  std::string path;
  std::vector<segment> segments;
};

jpl_ephemeris jpl_ephemeris::load(const std::string& path) {
  daf_file f(path);
  std::array<char, record_bytes> rec{};
  f.read_bytes(0, rec.data(), static_cast<std::size_t>(std::min<std::uint64_t>(f.size(), record_bytes)));
  if (f.size() < record_bytes ||
      (std::strncmp(rec.data(), "DAF/SPK", 7) != 0 && std::strncmp(rec.data(), "NAIF/DAF", 8) != 0)) {
    std::string id;
    for (int i = 0; i < 8; ++i) id += (rec[static_cast<std::size_t>(i)] >= ' ' && rec[static_cast<std::size_t>(i)] <= '~') ? rec[static_cast<std::size_t>(i)] : '?';
    f.fail("is not a DAF/SPK file (identification word '" + id + "', " + std::to_string(f.size()) + " bytes)");
  }
  const std::string locfmt(rec.data() + 88, 8);
  const bool little = host_is_little_endian();
  if (locfmt == "LTL-IEEE") {
    f.set_swap(!little);
  } else if (locfmt == "BIG-IEEE") {
    f.set_swap(little);
  } else {
    f.fail("has an unsupported binary format '" + locfmt + "' (expected LTL-IEEE or BIG-IEEE)");
  }
  const std::int32_t nd = f.to_int(rec.data() + 8);
  const std::int32_t ni = f.to_int(rec.data() + 12);
  const std::int32_t fward = f.to_int(rec.data() + 76);
  if (nd != 2 || ni != 6)
    f.fail("has ND=" + std::to_string(nd) + ", NI=" + std::to_string(ni) + " (an SPK file has ND=2, NI=6)");
  const int summary_words = nd + (ni + 1) / 2;  // 5

  auto d = std::make_shared<data>();
  d->path = path;
  std::int64_t next = fward;
  int records_seen = 0;
  while (next > 0) {
    if (++records_seen > 100000) f.fail("has a cycle in its summary-record chain");
    f.read_bytes(static_cast<std::uint64_t>(next - 1) * record_bytes, rec.data(), record_bytes);
    const double next_record = f.to_double(rec.data());
    const int nsum = static_cast<int>(f.to_double(rec.data() + 16));
    if (nsum < 0 || 3 + nsum * summary_words > 128) f.fail("has a corrupt summary record " + std::to_string(next));
    for (int i = 0; i < nsum; ++i) {
      const char* s = rec.data() + 24 + static_cast<std::size_t>(i) * summary_words * 8;
      segment seg;
      seg.info.begin_tdb = f.to_double(s);
      seg.info.end_tdb = f.to_double(s + 8);
      seg.info.target = f.to_int(s + 16);
      seg.info.center = f.to_int(s + 20);
      seg.info.frame = f.to_int(s + 24);
      seg.info.type = f.to_int(s + 28);
      const std::int32_t first = f.to_int(s + 32);
      const std::int32_t last = f.to_int(s + 36);
      if (seg.info.type == 2) {
        const std::vector<double> trailer = f.words(last - 3, last);
        seg.init = trailer[0];
        seg.intlen = trailer[1];
        seg.rsize = static_cast<int>(trailer[2]);
        seg.n = static_cast<int>(trailer[3]);
        seg.ncoef = (seg.rsize - 2) / 3;
        const std::string which = "segment " + std::to_string(seg.info.target) + " -> " + std::to_string(seg.info.center);
        if (!(seg.intlen > 0.0) || seg.n < 1 || seg.rsize < 5 || (seg.rsize - 2) % 3 != 0 ||
            seg.ncoef > max_coefficients ||
            static_cast<std::int64_t>(seg.n) * seg.rsize + 4 != static_cast<std::int64_t>(last) - first + 1)
          f.fail("has an inconsistent type 2 " + which + " (RSIZE " + std::to_string(seg.rsize) + ", N " +
                 std::to_string(seg.n) + ", words " + std::to_string(last - first + 1) + ")");
        seg.words = f.words(first, last - 4);
      }
      d->segments.push_back(std::move(seg));
    }
    next = static_cast<std::int64_t>(next_record);
  }
  if (d->segments.empty()) f.fail("has no segments");
  return jpl_ephemeris(std::move(d));
}

std::string jpl_ephemeris::default_path() { return data_path("ephemeris/de421_2000_2050.bsp"); }

jpl_ephemeris jpl_ephemeris::load_default() { return load(default_path()); }

const std::string& jpl_ephemeris::path() const {
  static const std::string none;
  return m_data ? m_data->path : none;
}

std::vector<jpl_ephemeris::segment_info> jpl_ephemeris::segments() const {
  std::vector<segment_info> out;
  if (m_data)
    for (const segment& s : m_data->segments) out.push_back(s.info);
  return out;
}

namespace {

/// The segment giving `body` at `t`: the last one in the file that covers t (SPICE precedence).
const segment& find_segment(const jpl_ephemeris::data& d, const std::string& path, int body, double t) {
  const segment* any = nullptr;
  for (auto it = d.segments.rbegin(); it != d.segments.rend(); ++it) {
    if (it->info.target != body) continue;
    if (it->info.type != 2 || it->info.frame != 1) {
      if (!any) any = &*it;
      continue;
    }
    if (t >= it->info.begin_tdb && t <= it->info.end_tdb) return *it;
    any = &*it;
  }
  if (!any) throw invalid_input("jpl_ephemeris: SPK file '" + path + "' has no segment for " + body_name(body));
  if (any->info.type != 2 || any->info.frame != 1)
    throw invalid_input("jpl_ephemeris: SPK file '" + path + "' gives " + body_name(body) + " only in a segment of type " +
                        std::to_string(any->info.type) + ", frame " + std::to_string(any->info.frame) +
                        " (supported: type 2, frame 1 = J2000/ICRF)");
  throw invalid_input("jpl_ephemeris: epoch " + tdb_text(t) + " is outside the coverage of SPK file '" + path + "' for " +
                      body_name(body) + " relative to " + body_name(any->info.center) + " (" +
                      tdb_text(any->info.begin_tdb) + " to " + tdb_text(any->info.end_tdb) + ")");
}

/// Adds sign * (position [km], velocity [km/s]) of segment `s` at `t` to r, v.
template <bool WithVelocity>
void add_segment(const segment& s, double t1, double t2, double sign, vec3& r, vec3& v) {
  int index = static_cast<int>(std::floor(((t1 - s.init) + t2) / s.intlen));
  index = std::clamp(index, 0, s.n - 1);
  const double* rec = s.words.data() + static_cast<std::size_t>(index) * s.rsize;
  const double mid = rec[0];
  const double radius = rec[1];
  const double x = ((t1 - mid) + t2) / radius;  // MID is a whole number of seconds in DE4xx
  const int nc = s.ncoef;
  std::array<double, max_coefficients> tk;
  std::array<double, max_coefficients> dtk;
  tk[0] = 1.0;
  dtk[0] = 0.0;
  if (nc > 1) {
    tk[1] = x;
    dtk[1] = 1.0;
  }
  for (int k = 2; k < nc; ++k) {
    tk[k] = 2.0 * x * tk[k - 1] - tk[k - 2];
    if (WithVelocity) dtk[k] = 2.0 * tk[k - 1] + 2.0 * x * dtk[k - 1] - dtk[k - 2];
  }
  const double* c = rec + 2;
  for (int axis = 0; axis < 3; ++axis, c += nc) {
    double p = 0.0;
    double dp = 0.0;
    for (int k = nc - 1; k >= 0; --k) {  // small terms first
      p += c[k] * tk[k];
      if (WithVelocity) dp += c[k] * dtk[k];
    }
    r[axis] += sign * p;
    if (WithVelocity) v[axis] += sign * dp / radius;
  }
}

}  // namespace

template <bool WithVelocity>
void jpl_ephemeris::evaluate(int target, int center, double t1, double t2, vec3& r, vec3& v) const {
  if (!m_data) throw invalid_input("jpl_ephemeris: no ephemeris loaded (use jpl_ephemeris::load)");
  const double t = t1 + t2;  // for segment selection and messages
  if (!std::isfinite(t)) throw invalid_input("jpl_ephemeris: non-finite TDB argument for file '" + m_data->path + "'");
  const data& d = *m_data;
  // Chains of segments from each body down to the SSB (or to the other body).
  std::array<const segment*, max_chain> up_target{};
  std::array<const segment*, max_chain> up_center{};
  int nt = 0;
  int nc = 0;
  auto chain = [&](int body, std::array<const segment*, max_chain>& out, int& n, int stop) {
    while (body != naif_id::solar_system_barycenter && body != stop) {
      if (n == max_chain) throw invalid_input("jpl_ephemeris: SPK file '" + d.path + "' has a centre chain too long for " + body_name(body));
      const segment& s = find_segment(d, d.path, body, t);
      out[static_cast<std::size_t>(n++)] = &s;
      body = s.info.center;
    }
  };
  chain(target, up_target, nt, center);
  if (nt == 0 || up_target[static_cast<std::size_t>(nt - 1)]->info.center != center) {
    // target's chain did not pass through center: go down from center too, drop the common tail.
    nt = 0;
    chain(target, up_target, nt, -1);
    chain(center, up_center, nc, -1);
    while (nt > 0 && nc > 0 && up_target[static_cast<std::size_t>(nt - 1)] == up_center[static_cast<std::size_t>(nc - 1)]) {
      --nt;
      --nc;
    }
  }
  r.setZero();
  v.setZero();
  if (target == center) return;
  for (int i = 0; i < nt; ++i) add_segment<WithVelocity>(*up_target[static_cast<std::size_t>(i)], t1, t2, 1.0, r, v);
  for (int i = 0; i < nc; ++i) add_segment<WithVelocity>(*up_center[static_cast<std::size_t>(i)], t1, t2, -1.0, r, v);
  r *= 1e3;  // km -> m
  if (WithVelocity) v *= 1e3;  // km/s -> m/s
}

cartesian_state jpl_ephemeris::state_tdb(int target, int center, double tdb_seconds, double tdb_seconds_extra) const {
  cartesian_state s;
  evaluate<true>(target, center, tdb_seconds, tdb_seconds_extra, s.r, s.v);
  return s;
}

vec3 jpl_ephemeris::position_tdb(int target, int center, double tdb_seconds, double tdb_seconds_extra) const {
  vec3 r;
  vec3 v;
  evaluate<false>(target, center, tdb_seconds, tdb_seconds_extra, r, v);
  return r;
}

namespace {
/// TDB seconds past J2000 in two parts: whole days from J2000 (exact) and the seconds of the day.
std::pair<double, double> tdb_two_part(const epoch& t) {
  const julian_date jd = t.to_julian_date(time_scale::tdb);
  return {(jd.jd1 - constants::jd_j2000) * constants::seconds_per_day, jd.jd2 * constants::seconds_per_day};
}
}  // namespace

cartesian_state jpl_ephemeris::state(int target, int center, const epoch& t) const {
  const auto [t1, t2] = tdb_two_part(t);
  return state_tdb(target, center, t1, t2);
}

vec3 jpl_ephemeris::position(int target, int center, const epoch& t) const {
  const auto [t1, t2] = tdb_two_part(t);
  return position_tdb(target, center, t1, t2);
}

double jpl_ephemeris::sun_moon_begin_tdb() const {
  if (!m_data) return std::numeric_limits<double>::quiet_NaN();
  double begin = -std::numeric_limits<double>::infinity();
  for (int body : {naif_id::sun, naif_id::earth_moon_barycenter, naif_id::earth, naif_id::moon}) {
    double b = std::numeric_limits<double>::infinity();
    for (const segment& s : m_data->segments)
      if (s.info.target == body && s.info.type == 2 && s.info.frame == 1) b = std::min(b, s.info.begin_tdb);
    begin = std::max(begin, b);
  }
  return begin;
}

double jpl_ephemeris::sun_moon_end_tdb() const {
  if (!m_data) return std::numeric_limits<double>::quiet_NaN();
  double end = std::numeric_limits<double>::infinity();
  for (int body : {naif_id::sun, naif_id::earth_moon_barycenter, naif_id::earth, naif_id::moon}) {
    double e = -std::numeric_limits<double>::infinity();
    for (const segment& s : m_data->segments)
      if (s.info.target == body && s.info.type == 2 && s.info.frame == 1) e = std::max(e, s.info.end_tdb);
    end = std::min(end, e);
  }
  return end;
}

bool jpl_ephemeris::covers(const epoch& t) const {
  if (!m_data) return false;
  const double s = tdb_seconds_past_j2000(t);
  return s >= sun_moon_begin_tdb() && s <= sun_moon_end_tdb();
}

double tdb_seconds_past_j2000(const epoch& t) {
  const julian_date jd = t.to_julian_date(time_scale::tdb);
  return ((jd.jd1 - constants::jd_j2000) + jd.jd2) * constants::seconds_per_day;
}

double tdb_seconds_past_j2000_fast(const epoch& t) {
  // TT seconds past J2000.0 TT: the epoch counts TAI seconds from 2000-01-01T12:00:00 TAI.
  const double tt = static_cast<double>(t.tai_whole_seconds()) + (t.tai_fraction() + constants::tt_minus_tai);
  const double T = tt / (constants::days_per_julian_century * constants::seconds_per_day);
  // Kaplan (2005), USNO Circular 179, eq. 2.6 [s].
  const double tdb_minus_tt =
      0.001657 * std::sin(628.3076 * T + 6.2401) + 0.000022 * std::sin(575.3385 * T + 4.2970) +
      0.000014 * std::sin(1256.6152 * T + 6.1969) + 0.000005 * std::sin(606.9777 * T + 4.0212) +
      0.000005 * std::sin(52.9691 * T + 0.4444) + 0.000002 * std::sin(21.3299 * T + 5.5431) +
      0.000010 * T * std::sin(628.3076 * T + 4.2490);
  return tt + tdb_minus_tt;
}

}  // namespace satforge
