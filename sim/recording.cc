#include "sim/recording.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "sim/hash.h"
#include "sim/sim_error.h"

namespace irl::sim {
namespace {

constexpr char kMagic[8] = {'I', 'R', 'L', 'R', 'E', 'C', '\0', '\n'};

template <typename T>
void Put(std::string& b, const T& v) {
  b.append(reinterpret_cast<const char*>(&v), sizeof(T));
}
void PutStr(std::string& b, const std::string& s) {
  Put(b, static_cast<std::uint32_t>(s.size()));
  b += s;
}
void PutDoubles(std::string& b, const std::vector<double>& v) {
  if (v.empty()) return;
  b.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(double));
}

class Reader {
 public:
  Reader(const std::string& b, const std::string& path) : b_(b), path_(path) {}
  template <typename T>
  T Get(const char* what) {
    Need(sizeof(T), what);
    T v;
    std::memcpy(&v, b_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  std::string GetStr(const char* what) {
    const auto n = Get<std::uint32_t>(what);
    Need(n, what);
    std::string s = b_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  std::vector<double> GetDoubles(std::size_t n, const char* what) {
    Need(n * sizeof(double), what);
    std::vector<double> v(n);
    if (n == 0) return v;  // v.data() may be null: memcpy(nullptr, ..., 0) is undefined
    std::memcpy(v.data(), b_.data() + pos_, n * sizeof(double));
    pos_ += n * sizeof(double);
    return v;
  }
  std::size_t pos() const { return pos_; }

 private:
  void Need(std::size_t n, const char* what) {
    if (n > b_.size() - pos_) {
      throw SimError(path_ + ": recording truncated at byte " + std::to_string(pos_) + " (reading " +
                     what + ")");
    }
  }
  const std::string& b_;
  const std::string& path_;
  std::size_t pos_ = 0;
};

}  // namespace

RecordingWriter::RecordingWriter(const World& world, const std::string& scenario_text,
                                 const std::string& meta)
    : nq_(world.model()->nq), nv_(world.model()->nv), nmocap_(world.model()->nmocap) {
  buf_.append(kMagic, sizeof(kMagic));
  Put(buf_, kRecordingVersion);
  PutStr(buf_, world.xml());
  PutStr(buf_, scenario_text);
  PutStr(buf_, meta);
  Put(buf_, static_cast<std::int32_t>(nq_));
  Put(buf_, static_cast<std::int32_t>(nmocap_));
  Put(buf_, static_cast<std::int32_t>(world.image_width()));
  Put(buf_, static_cast<std::int32_t>(world.image_height()));
  Put(buf_, static_cast<std::int32_t>(nv_));
}

void RecordingWriter::Append(const TickRecord& r) {
  if (static_cast<int>(r.qpos.size()) != nq_ || static_cast<int>(r.mocap_pos.size()) != 3 * nmocap_ ||
      static_cast<int>(r.mocap_quat.size()) != 4 * nmocap_) {
    throw SimError("RecordingWriter: tick record does not match the model's sizes");
  }
  buf_ += 'T';
  Put(buf_, r.tick);
  Put(buf_, r.time_s);
  PutDoubles(buf_, r.qpos);
  PutDoubles(buf_, r.mocap_pos);
  PutDoubles(buf_, r.mocap_quat);
  Put(buf_, r.wrist_hash);
  Put(buf_, r.scene_hash);
  Put(buf_, static_cast<std::uint8_t>(r.stepped ? 1 : 0));
  if (r.stepped) {
    for (double q : r.command.position) Put(buf_, q);
    Put(buf_, r.command.gripper_closing);
    Put(buf_, static_cast<std::uint8_t>(r.edited ? 1 : 0));
    if (r.edited) {
      if (static_cast<int>(r.edit_qpos.size()) != nq_ || static_cast<int>(r.edit_qvel.size()) != nv_ ||
          static_cast<int>(r.edit_mocap_pos.size()) != 3 * nmocap_ ||
          static_cast<int>(r.edit_mocap_quat.size()) != 4 * nmocap_) {
        throw SimError("RecordingWriter: the tick's edited state does not match the model's sizes");
      }
      PutDoubles(buf_, r.edit_qpos);
      PutDoubles(buf_, r.edit_qvel);
      PutDoubles(buf_, r.edit_mocap_pos);
      PutDoubles(buf_, r.edit_mocap_quat);
    }
  }
  PutStr(buf_, r.timeline);
  ++count_;
}

std::string RecordingWriter::Finish() {
  std::string out = buf_;
  out += 'E';
  Put(out, count_);
  Put(out, Fnv1a64(out.data(), out.size()));
  return out;
}

Recording ParseRecording(const std::string& bytes, const std::string& path) {
  if (bytes.size() < sizeof(kMagic) || std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0) {
    throw SimError(path + ": not an irlbench recording (bad magic number)");
  }
  // Checksum first: it covers everything before the last 8 bytes.
  if (bytes.size() < sizeof(kMagic) + 4 + 8) throw SimError(path + ": recording truncated");
  std::uint64_t stored;
  std::memcpy(&stored, bytes.data() + bytes.size() - 8, 8);
  const std::uint64_t actual = Fnv1a64(bytes.data(), bytes.size() - 8);
  Reader in(bytes, path);
  in.Get<std::uint64_t>("magic");
  const auto version = in.Get<std::uint32_t>("version");
  if (version < kOldestRecordingVersion || version > kRecordingVersion) {
    throw SimError(path + ": recording version " + std::to_string(version) +
                   " is not supported (this irlbench reads versions " +
                   std::to_string(kOldestRecordingVersion) + " to " + std::to_string(kRecordingVersion) + ")");
  }
  if (stored != actual) {
    throw SimError(path + ": recording checksum mismatch (file corrupted, truncated or edited)");
  }
  Recording rec;
  rec.version = version;
  rec.world_xml = in.GetStr("world_xml");
  rec.scenario_text = in.GetStr("scenario_text");
  rec.meta = in.GetStr("meta");
  rec.nq = in.Get<std::int32_t>("nq");
  rec.nmocap = in.Get<std::int32_t>("nmocap");
  rec.width = in.Get<std::int32_t>("width");
  rec.height = in.Get<std::int32_t>("height");
  if (version >= 2) rec.nv = in.Get<std::int32_t>("nv");
  if (rec.nq <= 0 || rec.nq > 100000 || rec.nmocap < 0 || rec.nmocap > 10000 || rec.nv < 0 ||
      rec.nv > 100000) {
    throw SimError(path + ": recording header has implausible sizes");
  }
  for (;;) {
    const char tag = in.Get<char>("tick tag");
    if (tag == 'E') {
      const auto n = in.Get<std::int64_t>("tick count");
      if (n != static_cast<std::int64_t>(rec.ticks.size())) {
        throw SimError(path + ": recording says " + std::to_string(n) + " ticks but holds " +
                       std::to_string(rec.ticks.size()));
      }
      // The trailer ends where the checksum begins: no bytes between, no overlap with it.
      if (in.pos() != bytes.size() - 8) {
        throw SimError(path + ": recording has " +
                       (in.pos() < bytes.size() - 8
                            ? std::to_string(bytes.size() - 8 - in.pos()) + " stray bytes after its end marker"
                            : std::string("no room for its checksum after the end marker")));
      }
      break;
    }
    if (tag != 'T') throw SimError(path + ": bad tick tag at byte " + std::to_string(in.pos() - 1));
    TickRecord r;
    r.tick = in.Get<std::int64_t>("tick");
    r.time_s = in.Get<double>("time");
    r.qpos = in.GetDoubles(rec.nq, "qpos");
    r.mocap_pos = in.GetDoubles(3 * rec.nmocap, "mocap_pos");
    r.mocap_quat = in.GetDoubles(4 * rec.nmocap, "mocap_quat");
    r.wrist_hash = in.Get<std::uint64_t>("wrist_hash");
    r.scene_hash = in.Get<std::uint64_t>("scene_hash");
    if (version >= 2) {
      const auto stepped = in.Get<std::uint8_t>("stepped");
      if (stepped > 1) throw SimError(path + ": bad stepped flag at byte " + std::to_string(in.pos() - 1));
      r.stepped = stepped == 1;
      if (r.stepped) {
        for (double& q : r.command.position) q = in.Get<double>("command");
        r.command.gripper_closing = in.Get<double>("command");
        const auto edited = in.Get<std::uint8_t>("edited");
        if (edited > 1) throw SimError(path + ": bad edited flag at byte " + std::to_string(in.pos() - 1));
        r.edited = edited == 1;
        if (r.edited) {
          r.edit_qpos = in.GetDoubles(rec.nq, "edited qpos");
          r.edit_qvel = in.GetDoubles(rec.nv, "edited qvel");
          r.edit_mocap_pos = in.GetDoubles(3 * rec.nmocap, "edited mocap_pos");
          r.edit_mocap_quat = in.GetDoubles(4 * rec.nmocap, "edited mocap_quat");
        }
      }
    }
    r.timeline = in.GetStr("timeline");
    rec.ticks.push_back(std::move(r));
  }
  return rec;
}

Recording ReadRecording(const std::string& path) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) throw SimError(path + ": no such file");
  if (std::filesystem::is_directory(status)) {
    throw SimError(path + ": is a directory; expected a recording (episode.rec)");
  }
  std::ifstream f(path, std::ios::binary);
  if (!f) throw SimError(path + ": cannot be opened for reading (permissions?)");
  std::ostringstream s;
  s << f.rdbuf();
  return ParseRecording(s.str(), path);
}

TickRecord CaptureTick(const World& world, const SimState& state) {
  const mjModel* m = world.model();
  const mjData* d = state.data();
  TickRecord r;
  r.tick = state.tick;
  r.time_s = d->time;
  r.qpos.assign(d->qpos, d->qpos + m->nq);
  r.mocap_pos.assign(d->mocap_pos, d->mocap_pos + 3 * m->nmocap);
  r.mocap_quat.assign(d->mocap_quat, d->mocap_quat + 4 * m->nmocap);
  return r;
}

MovableState CaptureMovable(const World& world, const SimState& state) {
  const mjModel* m = world.model();
  const mjData* d = state.data();
  MovableState s;
  s.qpos.assign(d->qpos, d->qpos + m->nq);
  s.qvel.assign(d->qvel, d->qvel + m->nv);
  s.mocap_pos.assign(d->mocap_pos, d->mocap_pos + 3 * m->nmocap);
  s.mocap_quat.assign(d->mocap_quat, d->mocap_quat + 4 * m->nmocap);
  return s;
}

namespace {
// Bitwise: a moved body is an edit even when the change is below any tolerance.
bool SameBits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}
}  // namespace

void SetStepInput(const World& world, const SimState& state, const MovableState* before_operators,
                  const io::ArmCommand& command, TickRecord* record) {
  record->stepped = true;
  record->command = command;
  record->edited = false;
  if (!before_operators) return;
  MovableState now = CaptureMovable(world, state);
  if (SameBits(now.qpos, before_operators->qpos) && SameBits(now.qvel, before_operators->qvel) &&
      SameBits(now.mocap_pos, before_operators->mocap_pos) && SameBits(now.mocap_quat, before_operators->mocap_quat)) {
    return;
  }
  record->edited = true;
  record->edit_qpos = std::move(now.qpos);
  record->edit_qvel = std::move(now.qvel);
  record->edit_mocap_pos = std::move(now.mocap_pos);
  record->edit_mocap_quat = std::move(now.mocap_quat);
}

void RestoreTick(const World& world, SimState& state, const TickRecord& r) {
  const mjModel* m = world.model();
  mjData* d = state.data();
  if (static_cast<int>(r.qpos.size()) != m->nq || static_cast<int>(r.mocap_pos.size()) != 3 * m->nmocap ||
      static_cast<int>(r.mocap_quat.size()) != 4 * m->nmocap) {
    throw SimError("recorded tick does not match the model");
  }
  std::copy(r.qpos.begin(), r.qpos.end(), d->qpos);
  std::copy(r.mocap_pos.begin(), r.mocap_pos.end(), d->mocap_pos);
  std::copy(r.mocap_quat.begin(), r.mocap_quat.end(), d->mocap_quat);
  d->time = r.time_s;
  state.tick = r.tick;
  RefreshKinematics(world, state);
}

}  // namespace irl::sim
