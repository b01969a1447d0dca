#include "particles/checkpoint.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/error.hpp"
#include "common/hash.hpp"
#include "common/output.hpp"

namespace geo::particles::checkpoint {

namespace {

constexpr std::uint32_t kByteOrderMark = 0x01020304u;

/// Writes all of `data` to fd; false on any error (errno set).
bool write_all(int fd, const char* data, std::size_t n) {
  while (n > 0) {
    const ssize_t k = ::write(fd, data, n);
    if (k < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += k;
    n -= static_cast<std::size_t>(k);
  }
  return true;
}

template <class T>
void put(std::string& s, const T& v) {
  s.append(reinterpret_cast<const char*>(&v), sizeof v);
}

}  // namespace

// ---- Writer ----------------------------------------------------------------------------------

void Writer::raw(const void* p, std::size_t n) {
  if (n > 0) buf_.append(static_cast<const char*>(p), n);  // an empty array's data() may be null
}

void Writer::section(std::string_view name) { str(name); }

void Writer::str(std::string_view s) {
  u64(s.size());
  raw(s.data(), s.size());
}

void Writer::f64s(const std::vector<double>& v) {
  u64(v.size());
  raw(v.data(), v.size() * sizeof(double));
}

void Writer::i32s(const std::vector<int>& v) {
  u64(v.size());
  raw(v.data(), v.size() * sizeof(int));
}

void Writer::i64s(const std::vector<long>& v) {
  u64(v.size());
  raw(v.data(), v.size() * sizeof(long));
}

void Writer::i8s(const std::vector<signed char>& v) {
  u64(v.size());
  raw(v.data(), v.size());
}

void Writer::mat2s(const std::vector<Mat2>& v) {
  u64(v.size());
  for (const Mat2& m : v) raw(m.data(), 4 * sizeof(double));
}

void Writer::state(const models::State& s) {
  raw(s.stress.data(), 9 * sizeof(double));
  u64(static_cast<std::uint64_t>(s.internal.size()));
  raw(s.internal.data(), static_cast<std::size_t>(s.internal.size()) * sizeof(double));
}

void Writer::states(const std::vector<models::State>& v) {
  u64(v.size());
  for (const models::State& s : v) state(s);
}

// ---- Reader ----------------------------------------------------------------------------------

void Reader::raw(void* p, std::size_t n) {
  if (n > buf_.size() - pos_) throw Error("truncated payload");
  if (n == 0) return;  // an empty array's data() may be null (memcpy's arguments must not be)
  std::memcpy(p, buf_.data() + pos_, n);
  pos_ += n;
}

std::size_t Reader::count(std::size_t item_size) {
  const std::uint64_t n = u64();
  if (item_size > 0 && n > (buf_.size() - pos_) / item_size) throw Error("truncated payload");
  return static_cast<std::size_t>(n);
}

void Reader::section(std::string_view name) {
  const std::string s = str();
  if (s != name)
    throw Error("section \"" + std::string(name) + "\" expected, found \"" + s.substr(0, 40) +
                "\"");
}

std::uint64_t Reader::u64() {
  std::uint64_t v;
  raw(&v, sizeof v);
  return v;
}

std::int64_t Reader::i64() {
  std::int64_t v;
  raw(&v, sizeof v);
  return v;
}

double Reader::f64() {
  double v;
  raw(&v, sizeof v);
  return v;
}

std::string Reader::str() {
  std::string s(count(1), '\0');
  raw(s.data(), s.size());
  return s;
}

std::vector<double> Reader::f64s() {
  std::vector<double> v(count(sizeof(double)));
  raw(v.data(), v.size() * sizeof(double));
  return v;
}

std::vector<int> Reader::i32s() {
  std::vector<int> v(count(sizeof(int)));
  raw(v.data(), v.size() * sizeof(int));
  return v;
}

std::vector<long> Reader::i64s() {
  std::vector<long> v(count(sizeof(long)));
  raw(v.data(), v.size() * sizeof(long));
  return v;
}

std::vector<signed char> Reader::i8s() {
  std::vector<signed char> v(count(1));
  raw(v.data(), v.size());
  return v;
}

std::vector<Mat2> Reader::mat2s() {
  std::vector<Mat2> v(count(4 * sizeof(double)));
  for (Mat2& m : v) raw(m.data(), 4 * sizeof(double));
  return v;
}

models::State Reader::state() {
  models::State s;
  raw(s.stress.data(), 9 * sizeof(double));
  const std::size_t n = count(sizeof(double));
  if (n > static_cast<std::size_t>(models::kMaxInternal)) throw Error("bad internal-state size");
  s.internal.resize(static_cast<Eigen::Index>(n));
  raw(s.internal.data(), n * sizeof(double));
  return s;
}

std::vector<models::State> Reader::states() {
  std::vector<models::State> v(count(9 * sizeof(double) + 8));
  for (models::State& s : v) s = state();
  return v;
}

void Reader::finish() const {
  if (pos_ != buf_.size()) throw Error("unread bytes at the end of the payload");
}

// ---- files -----------------------------------------------------------------------------------

std::string build_id() {
  // The version stamp is taken when the build is configured; the hash of the executable itself
  // tells any two builds apart.
  static const std::string id = [] {
    const Json b = build_info();
    std::ifstream exe("/proc/self/exe", std::ios::binary);
    std::stringstream ss;
    ss << exe.rdbuf();
    return b.at("program_version").get<std::string>() + " " +
           b.at("git_revision").get<std::string>() + " " + b.at("compiler").get<std::string>() +
           " executable " + (exe ? hex64(fnv1a64(ss.str())) : std::string("unknown"));
  }();
  return id;
}

void write_file(const std::string& path, const Header& header, const std::string& payload) {
  std::string head(kMagic, sizeof kMagic);
  put(head, kVersion);
  put(head, kByteOrderMark);
  put(head, header.input_hash);
  put(head, static_cast<std::uint64_t>(header.build_id.size()));
  head += header.build_id;
  put(head, static_cast<std::uint64_t>(payload.size()));
  put(head, fnv1a64(payload));

  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw IoError(path + ": cannot write checkpoint: " + std::strerror(errno));
  const bool ok = write_all(fd, head.data(), head.size()) &&
                  write_all(fd, payload.data(), payload.size()) && ::fsync(fd) == 0;
  const int err = errno;
  if (::close(fd) != 0 || !ok) {
    ::unlink(tmp.c_str());
    throw IoError(path + ": cannot write checkpoint: " + std::strerror(ok ? errno : err));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    ::unlink(tmp.c_str());
    throw IoError(path + ": cannot rename checkpoint: " + std::strerror(e));
  }
  // The rename is durable once the folder is synced.
  std::string dir = std::filesystem::path(path).parent_path().string();
  if (dir.empty()) dir = ".";
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

Reader read_file(const std::string& path, Header& header) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string file = ss.str();
  std::size_t pos = 0;
  auto take = [&](void* p, std::size_t n) {
    if (n > file.size() - pos) throw Error(path + ": truncated checkpoint");
    std::memcpy(p, file.data() + pos, n);
    pos += n;
  };
  char magic[sizeof kMagic];
  take(magic, sizeof magic);
  if (std::memcmp(magic, kMagic, sizeof kMagic) != 0)
    throw Error(path + ": not a particle checkpoint (bad magic)");
  std::uint32_t version = 0, bom = 0;
  take(&version, sizeof version);
  take(&bom, sizeof bom);
  if (bom != kByteOrderMark) throw Error(path + ": written on a machine of another byte order");
  if (version != kVersion)
    throw Error(path + ": checkpoint format version " + std::to_string(version) +
                ", this build reads version " + std::to_string(kVersion));
  std::uint64_t n = 0, size = 0, sum = 0;
  take(&header.input_hash, sizeof header.input_hash);
  take(&n, sizeof n);
  if (n > file.size() - pos) throw Error(path + ": truncated checkpoint");
  header.build_id = file.substr(pos, n);
  pos += n;
  take(&size, sizeof size);
  take(&sum, sizeof sum);
  if (size != file.size() - pos) throw Error(path + ": truncated checkpoint");
  std::string payload = file.substr(pos);
  if (fnv1a64(payload) != sum) throw Error(path + ": corrupt checkpoint (checksum)");
  return Reader(std::move(payload));
}

// ---- particle data ---------------------------------------------------------------------------

void save(Writer& w, const engine::ParticleData& d) {
  w.section("particle_data");
  for (int n : {d.n_free, d.n_dummy_end, d.n_op, d.n_total}) w.i64(n);
  w.u64(d.kind.size());
  for (const auto* v : {&d.x, &d.y, &d.X, &d.Y, &d.vx, &d.vy, &d.ax, &d.ay, &d.rho, &d.rho_next,
                        &d.c, &d.theta, &d.spin})
    w.f64s(*v);
  w.states(d.state);
  for (const auto* v : {&d.F, &d.F_new, &d.L_A, &d.L}) w.mat2s(*v);
  w.i64s(d.floor_resets);
  w.i64s(d.dilation_caps);
  w.i8s(d.status);
  // The reference of the last reset (options.reference_update; empty before one).
  for (const auto* v : {&d.Xr, &d.Yr, &d.rho_ref}) w.f64s(*v);
  for (const auto* v : {&d.F_ref, &d.F_rel}) w.mat2s(*v);
}

void restore(Reader& r, engine::ParticleData& d) {
  r.section("particle_data");
  const long n_free = r.i64(), n_dummy_end = r.i64(), n_op = r.i64(), n_total = r.i64();
  const std::uint64_t size = r.u64();
  if (n_free != d.n_free || size != d.kind.size() || n_total > static_cast<long>(size) ||
      n_op > n_total || n_dummy_end > n_total)
    throw Error("the checkpoint's particles are not the input's");
  d.n_dummy_end = static_cast<int>(n_dummy_end);
  d.n_op = static_cast<int>(n_op);
  d.n_total = static_cast<int>(n_total);
  auto sized = [&](auto v) {
    if (v.size() != size) throw Error("the checkpoint's particle arrays are not the input's");
    return v;
  };
  for (auto* v : {&d.x, &d.y, &d.X, &d.Y, &d.vx, &d.vy, &d.ax, &d.ay, &d.rho, &d.rho_next, &d.c,
                  &d.theta, &d.spin})
    *v = sized(r.f64s());
  d.state = sized(r.states());
  for (auto* v : {&d.F, &d.F_new, &d.L_A, &d.L}) *v = sized(r.mat2s());
  d.floor_resets = sized(r.i64s());
  d.dilation_caps = sized(r.i64s());
  d.status = sized(r.i8s());
  auto sized_or_empty = [&](auto v) { return v.empty() ? v : sized(std::move(v)); };
  for (auto* v : {&d.Xr, &d.Yr, &d.rho_ref}) *v = sized_or_empty(r.f64s());
  for (auto* v : {&d.F_ref, &d.F_rel}) *v = sized_or_empty(r.mat2s());
  if (d.Xr.size() != d.Yr.size() || d.Xr.size() != d.rho_ref.size() ||
      d.Xr.size() != d.F_ref.size() || d.Xr.size() != d.F_rel.size())
    throw Error("the checkpoint's reference configuration is incomplete");
}

}  // namespace geo::particles::checkpoint
