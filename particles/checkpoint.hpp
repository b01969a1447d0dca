#pragma once
/// Checkpoint files of a particle run (docs/interface.md, "Checkpoints"): a binary payload of
/// named sections written bit-exactly (doubles as their IEEE 754 bytes), behind a header with
/// a magic, the format version, the input hash and the build id, and a checksum of the
/// payload. Written atomically (temporary file, fsync, rename, fsync of the folder).
///
/// Version rule: kVersion changes whenever what a section holds, or the order of the
/// sections, changes; a reader accepts only its own version (a checkpoint is resumed by the
/// build that wrote it, which the build id checks too).
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "models/model.hpp"
#include "particles/deformation.hpp"
#include "particles/engine/particle_data.hpp"

namespace geo::particles::checkpoint {

inline constexpr char kMagic[8] = {'G', 'E', 'O', 'P', 'C', 'K', 'P', 'T'};
/// 3: the reference reset; 4: X, Y (shifting); 5: the options.max_dilation counters
inline constexpr std::uint32_t kVersion = 5;
/// The file's name in a run's output folder.
inline constexpr const char* kFileName = "checkpoint.bin";

/// A checkpoint that cannot be used (unreadable, truncated, corrupt, another version, input or
/// build); what() says why.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Appends values to a payload (native byte order; the header's byte-order mark refuses a
/// machine of the other order).
class Writer {
 public:
  /// A section mark: the reader checks it (a misplaced read fails loudly).
  void section(std::string_view name);
  void u64(std::uint64_t v) { raw(&v, sizeof v); }
  void i64(std::int64_t v) { raw(&v, sizeof v); }
  void f64(double v) { raw(&v, sizeof v); }
  void str(std::string_view s);
  void f64s(const std::vector<double>& v);
  void i32s(const std::vector<int>& v);
  void i64s(const std::vector<long>& v);
  void i8s(const std::vector<signed char>& v);
  void mat2s(const std::vector<Mat2>& v);
  void state(const models::State& s);
  void states(const std::vector<models::State>& v);
  const std::string& data() const { return buf_; }

 private:
  void raw(const void* p, std::size_t n);
  std::string buf_;
};

/// Reads a payload in the order it was written; throws Error at its end or a wrong section.
class Reader {
 public:
  explicit Reader(std::string data) : buf_(std::move(data)) {}
  void section(std::string_view name);
  std::uint64_t u64();
  std::int64_t i64();
  double f64();
  std::string str();
  std::vector<double> f64s();
  std::vector<int> i32s();
  std::vector<long> i64s();
  std::vector<signed char> i8s();
  std::vector<Mat2> mat2s();
  models::State state();
  std::vector<models::State> states();
  /// Throws Error unless every byte was read.
  void finish() const;

 private:
  void raw(void* p, std::size_t n);
  std::size_t count(std::size_t item_size);
  std::string buf_;
  std::size_t pos_ = 0;
};

struct Header {
  std::uint64_t input_hash = 0;  ///< fnv1a64 of the resolved input (run_checkpoint.hpp)
  std::string build_id;          ///< program version, git revision, compiler
};

/// This build's id: program version, git revision, compiler and the FNV-1a hash of the running
/// executable's bytes.
std::string build_id();

/// Writes header + payload to `path` atomically (path + ".tmp.<pid>", fsync, rename, fsync of the
/// folder). Throws IoError (the previous file at `path` is then left as it was).
void write_file(const std::string& path, const Header& header, const std::string& payload);
/// Reads a file written by write_file: its header, and its payload once the magic, byte
/// order, version and checksum are right. Throws Error.
Reader read_file(const std::string& path, Header& header);

/// The engine's per-particle arrays a step reads (engine/particle_data.hpp; the constant ones,
/// rebuilt from the input, are checked by size only).
void save(Writer& w, const engine::ParticleData& d);
void restore(Reader& r, engine::ParticleData& d);

}  // namespace geo::particles::checkpoint
