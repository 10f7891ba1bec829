// plans.csv and grf.bin (certificate_log.hpp; SW-HARN-016).
#include "steepwalk/harness/certificate_log.hpp"

#include <cinttypes>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace steepwalk::harness {

namespace {

constexpr char kMagic[8] = {'S', 'W', 'G', 'R', 'F', '0', '1', '\n'};
constexpr int kRegionColumns = 32;

std::FILE* open_or_throw(const std::string& path, const char* what) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) throw std::invalid_argument(std::string("cannot write the ") + what + " '" + path + "'");
  return f;
}

void put(std::FILE* f, const void* p, std::size_t n) noexcept { (void)std::fwrite(p, 1, n, f); }

}  // namespace

// ---- plans.csv ----

std::string PlanLog::header() {
  std::string h = "sequence,t_s,swing_leg,stance_leg_0,stance_leg_1,stance_leg_2";
  for (int k = 0; k < 3; ++k)
    for (const char* c : {"x", "y", "z"}) h += ",p" + std::to_string(k) + "_" + c;
  h += ",target_x,target_y,target_z,stability_margin_m,triangle_margin_m,region_margin_m,region_valid,"
       "num_region_vertices";
  for (int k = 0; k < kRegionColumns; ++k) h += ",v" + std::to_string(k) + "_x,v" + std::to_string(k) + "_y";
  return h;
}

PlanLog::PlanLog(const std::string& path) : file_(open_or_throw(path, "plan log")) {
  std::fprintf(file_, "%s\n", header().c_str());
}

PlanLog::~PlanLog() {
  if (file_ != nullptr) std::fclose(file_);
}

void PlanLog::observe(double t_s, const sw_step_plan& p) noexcept {
  if (p.sequence == 0 || p.sequence == last_sequence_) return;
  last_sequence_ = p.sequence;
  std::fprintf(file_, "%" PRIu64 ",%.17g,%d,%d,%d,%d", p.sequence, t_s, p.swing_leg, p.stance_leg[0], p.stance_leg[1],
               p.stance_leg[2]);
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 3; ++i) std::fprintf(file_, ",%.17g", p.stance_p_W[k][i]);
  std::fprintf(file_, ",%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d,%d", p.com_target_W[0], p.com_target_W[1],
               p.com_target_W[2], p.stability_margin_m, p.triangle_margin_m, p.region_margin_m, p.region_valid,
               p.num_region_vertices);
  for (int k = 0; k < kRegionColumns; ++k) {
    if (k < p.num_region_vertices)
      std::fprintf(file_, ",%.17g,%.17g", p.region_vertex_xy[k][0], p.region_vertex_xy[k][1]);
    else
      std::fprintf(file_, ",,");
  }
  std::fprintf(file_, "\n");
}

std::vector<PlanRow> read_plans(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot read the plan log '" + path + "'");
  std::string line;
  if (!std::getline(in, line) || line != PlanLog::header())
    throw std::invalid_argument(path + ": line 1 is not the plans.csv header");
  std::vector<PlanRow> rows;
  long number = 1;
  while (std::getline(in, line)) {
    ++number;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    while (cells.size() < static_cast<std::size_t>(23 + 2 * kRegionColumns)) cells.emplace_back();
    const auto num = [&](std::size_t i) {
      try {
        std::size_t used = 0;
        const double v = std::stod(cells[i], &used);
        if (used != cells[i].size()) throw std::invalid_argument("trailing characters");
        return v;
      } catch (const std::exception&) {
        throw std::invalid_argument(path + ": line " + std::to_string(number) + ", column " + std::to_string(i + 1) +
                                    ": '" + cells[i] + "' is not a number");
      }
    };
    PlanRow r;
    r.sequence = static_cast<std::uint64_t>(num(0));
    r.t_s = num(1);
    r.swing_leg = static_cast<int>(num(2));
    for (std::size_t k = 0; k < 3; ++k) r.stance_leg[k] = static_cast<int>(num(3 + k));
    for (std::size_t k = 0; k < 3; ++k)
      for (std::size_t i = 0; i < 3; ++i) r.stance_p_W[k][i] = num(6 + 3 * k + i);
    for (std::size_t i = 0; i < 3; ++i) r.com_target_W[i] = num(15 + i);
    r.stability_margin_m = num(18);
    r.triangle_margin_m = num(19);
    r.region_margin_m = num(20);
    r.region_valid = num(21) != 0.0;
    const int n = static_cast<int>(num(22));
    if (n < 0 || n > kRegionColumns)
      throw std::invalid_argument(path + ": line " + std::to_string(number) + ": " + std::to_string(n) +
                                  " region vertices (0 … 32)");
    for (int k = 0; k < n; ++k)
      r.region_xy.push_back({num(23 + 2 * static_cast<std::size_t>(k)), num(24 + 2 * static_cast<std::size_t>(k))});
    rows.push_back(std::move(r));
  }
  return rows;
}

// ---- swings.csv ----

std::string SwingLog::header() {
  std::string h = "swing,leg,t_s,tau_s,base_x,base_y,base_z,roll,pitch,yaw";
  for (int j = 0; j < 12; ++j) h += ",q_ref_" + std::to_string(j);
  for (int j = 0; j < 12; ++j) h += ",q_" + std::to_string(j);
  return h;
}

SwingLog::SwingLog(const std::string& path, const std::string& terrain, double angle_deg,
                   const std::array<double, 4>& box_step)
    : file_(open_or_throw(path, "swing log")) {
  std::fprintf(file_, "# terrain=%s angle_deg=%.17g box_step=%.17g,%.17g,%.17g,%.17g\n%s\n", terrain.c_str(), angle_deg,
               box_step[0], box_step[1], box_step[2], box_step[3], header().c_str());
}

SwingLog::~SwingLog() {
  if (file_ != nullptr) std::fclose(file_);
}

void SwingLog::observe(double t_s, std::int32_t phase, std::int32_t swing_leg, const double (&base_pos_W)[3],
                       const double (&base_rpy)[3], const double (&q_ref)[12], const double (&q)[12]) noexcept {
  if (phase != SW_PHASE_SWING || swing_leg < 0) {
    if (leg_ >= 0) ++index_;
    leg_ = -1;
    return;
  }
  if (swing_leg != leg_) {
    if (leg_ >= 0) ++index_;
    leg_ = swing_leg;
    start_s_ = t_s;
    last_s_ = -1.0;
  }
  if (last_s_ >= 0.0 && t_s - last_s_ < 0.005 - 1e-9) return;
  last_s_ = t_s;
  std::fprintf(file_, "%d,%d,%.17g,%.17g", index_, swing_leg, t_s, t_s - start_s_);
  for (double v : base_pos_W) std::fprintf(file_, ",%.17g", v);
  for (double v : base_rpy) std::fprintf(file_, ",%.17g", v);
  for (double v : q_ref) std::fprintf(file_, ",%.17g", v);
  for (double v : q) std::fprintf(file_, ",%.17g", v);
  std::fprintf(file_, "\n");
}

SwingLogData read_swings(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot read the swing log '" + path + "'");
  SwingLogData d;
  std::string line;
  if (!std::getline(in, line) || line.rfind("# terrain=", 0) != 0)
    throw std::invalid_argument(path + ": line 1 does not name the terrain");
  {
    std::stringstream ss(line.substr(10));
    std::string angle, box;
    ss >> d.terrain >> angle >> box;
    if (angle.rfind("angle_deg=", 0) != 0) throw std::invalid_argument(path + ": line 1 has no angle_deg");
    d.angle_deg = std::stod(angle.substr(10));
    if (!box.empty()) {  // absent in the logs written before box steps existed (then no box)
      if (box.rfind("box_step=", 0) != 0) throw std::invalid_argument(path + ": line 1: '" + box + "' is not box_step=");
      std::stringstream bs(box.substr(9));
      std::string cell;
      for (double& v : d.box_step) {
        if (!std::getline(bs, cell, ',')) throw std::invalid_argument(path + ": line 1: box_step needs 4 numbers");
        v = std::stod(cell);
      }
    }
  }
  if (!std::getline(in, line) || line != SwingLog::header())
    throw std::invalid_argument(path + ": line 2 is not the swings.csv header");
  long number = 2;
  while (std::getline(in, line)) {
    ++number;
    std::vector<double> v;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) {
      try {
        v.push_back(std::stod(cell));
      } catch (const std::exception&) {
        throw std::invalid_argument(path + ": line " + std::to_string(number) + ": '" + cell + "' is not a number");
      }
    }
    if (v.size() != 34)
      throw std::invalid_argument(path + ": line " + std::to_string(number) + " has " + std::to_string(v.size()) +
                                  " columns, not 34");
    SwingSample s;
    s.swing = static_cast<int>(v[0]);
    s.leg = static_cast<int>(v[1]);
    s.t_s = v[2];
    s.tau_s = v[3];
    for (std::size_t i = 0; i < 3; ++i) s.base_pos_W[i] = v[4 + i], s.base_rpy[i] = v[7 + i];
    for (std::size_t j = 0; j < 12; ++j) s.q_ref[j] = v[10 + j], s.q[j] = v[22 + j];
    d.samples.push_back(s);
  }
  return d;
}

// ---- grf.bin ----

GrfLog::GrfLog(const std::string& path) : file_(open_or_throw(path, "GRF log")) { put(file_, kMagic, sizeof kMagic); }

GrfLog::~GrfLog() {
  if (file_ != nullptr) std::fclose(file_);
}

void GrfLog::observe(std::uint32_t tick, const sw_grf_record& g) noexcept {
  std::uint8_t mask = 0;
  std::array<int, 4> contact_of{-1, -1, -1, -1};
  for (int i = 0; i < g.num_contacts && i < 4; ++i) {
    const int leg = g.leg[i];
    if (leg < 0 || leg > 3) continue;
    mask = static_cast<std::uint8_t>(mask | (1U << leg));
    contact_of[static_cast<std::size_t>(leg)] = i;
  }
  for (int leg = 0; leg < 4; ++leg) {
    const int i = contact_of[static_cast<std::size_t>(leg)];
    if (i < 0) continue;
    std::array<double, 14> r{};
    for (int k = 0; k < 3; ++k) {
      r[static_cast<std::size_t>(k)] = g.normal_W[i][k];
      r[static_cast<std::size_t>(3 + k)] = g.tangent1_W[i][k];
      r[static_cast<std::size_t>(6 + k)] = g.tangent2_W[i][k];
    }
    r[9] = g.mu_row[i];
    r[10] = g.f_min_N[i];
    r[11] = g.f_max_N[i];
    r[12] = g.kkt_tolerance;
    r[13] = g.diamond != 0 ? 1.0 : 0.0;
    std::array<double, 14>& last = rows_[static_cast<std::size_t>(leg)];
    if (have_rows_[static_cast<std::size_t>(leg)] && std::memcmp(last.data(), r.data(), sizeof r) == 0) continue;
    last = r;
    have_rows_[static_cast<std::size_t>(leg)] = true;
    const char tag = 'S';
    const auto l = static_cast<std::uint8_t>(leg);
    put(file_, &tag, 1);
    put(file_, &l, 1);
    put(file_, r.data(), sizeof r);
  }
  const char tag = 'T';
  const std::uint8_t certified = g.certified != 0 ? 1 : 0;
  put(file_, &tag, 1);
  put(file_, &tick, sizeof tick);
  put(file_, &certified, 1);
  put(file_, &mask, 1);
  for (int leg = 0; leg < 4; ++leg) {
    const int i = contact_of[static_cast<std::size_t>(leg)];
    if (i >= 0) put(file_, g.force_W[i], sizeof g.force_W[i]);
  }
}

std::uint64_t read_grf_log(const std::string& path, const std::function<void(const GrfTick&)>& f) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument("cannot read the GRF log '" + path + "'");
  const auto fail = [&](const std::string& what) {
    throw std::invalid_argument(path + ": " + what + " at byte " + std::to_string(static_cast<long long>(in.tellg())));
  };
  char magic[8] = {};
  if (!in.read(magic, sizeof magic) || std::memcmp(magic, kMagic, sizeof kMagic) != 0) fail("not a grf.bin (header)");
  std::array<bool, 4> have{};
  GrfTick t;
  std::uint64_t ticks = 0;
  char tag = 0;
  while (in.read(&tag, 1)) {
    if (tag == 'S') {
      std::uint8_t leg = 0;
      std::array<double, 14> r{};
      if (!in.read(reinterpret_cast<char*>(&leg), 1) || !in.read(reinterpret_cast<char*>(r.data()), sizeof r))
        fail("truncated row record");
      if (leg > 3) fail("row record of leg " + std::to_string(leg));
      GrfRows& g = t.rows[leg];
      for (std::size_t k = 0; k < 3; ++k) g.normal[k] = r[k], g.t1[k] = r[3 + k], g.t2[k] = r[6 + k];
      g.mu_row = r[9];
      g.f_min_N = r[10];
      g.f_max_N = r[11];
      g.kkt_tolerance = r[12];
      g.diamond = r[13] != 0.0;
      have[leg] = true;
    } else if (tag == 'T') {
      std::uint8_t certified = 0;
      if (!in.read(reinterpret_cast<char*>(&t.tick), sizeof t.tick) || !in.read(reinterpret_cast<char*>(&certified), 1) ||
          !in.read(reinterpret_cast<char*>(&t.mask), 1))
        fail("truncated tick record");
      if (t.mask > 15) fail("leg mask " + std::to_string(t.mask));
      t.certified = certified != 0;
      for (std::size_t leg = 0; leg < 4; ++leg) {
        if ((t.mask & (1U << leg)) == 0) continue;
        if (!have[leg]) fail("tick " + std::to_string(t.tick) + " uses leg " + std::to_string(leg) + " before its rows");
        if (!in.read(reinterpret_cast<char*>(t.force_W[leg].data()), 3 * sizeof(double))) fail("truncated force");
      }
      f(t);
      ++ticks;
    } else {
      fail(std::string("unknown record '") + tag + "'");
    }
  }
  return ticks;
}

}  // namespace steepwalk::harness
