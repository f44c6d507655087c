// rosbag2 sqlite3 storage: metadata.yaml names the .db3 files; each has a `topics` table
// (id, name, type, serialization_format) and a `messages` table (id, topic_id, timestamp
// [ns], data). Opening reads ids and stamps only; fetch() selects one row's data.
#include <sqlite3.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "io/file_key.h"
#include "io/ros2/ros2_dataset.h"

namespace agrimap::io {
namespace {

namespace fs = std::filesystem;

struct Metadata {
  std::string storage = "sqlite3";
  std::string compression;
  std::vector<std::string> files;
};

std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" \t\r\"'");
  const auto e = s.find_last_not_of(" \t\r\"'");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

// The few keys agrimap needs from rosbag2's metadata.yaml, read line by line.
Expected<Metadata> read_metadata(const std::string& path) {
  std::ifstream in(path);
  if (!in) return Error{path + ": cannot open"};
  Metadata m;
  std::string line;
  bool in_files = false;
  while (std::getline(in, line)) {
    const std::string t = trim(line);
    if (in_files && t.rfind("- ", 0) == 0) {
      m.files.push_back(trim(t.substr(2)));
      continue;
    }
    in_files = t == "relative_file_paths:";
    if (t.rfind("storage_identifier:", 0) == 0) m.storage = trim(t.substr(19));
    if (t.rfind("compression_format:", 0) == 0) m.compression = trim(t.substr(19));
  }
  if (line.empty() && m.files.empty() && !in.eof()) return Error{path + ": read error"};
  return m;
}

class SqliteBag : public Ros2Dataset {
 public:
  explicit SqliteBag(std::string path) : Ros2Dataset(std::move(path)) {}
  ~SqliteBag() override {
    for (auto& d : dbs_) {
      if (d.select) sqlite3_finalize(d.select);
      if (d.db) sqlite3_close(d.db);
    }
  }
  std::string format() const override { return "rosbag2-sqlite3"; }
  Status add_file(const std::string& file);
  void done() { finish_index(); }
  void set_key(std::uint64_t k) { content_key_ = k; }

 protected:
  Expected<std::string> fetch(const Topic& t, const Entry& e) override {
    auto& d = dbs_[e.a];
    sqlite3_reset(d.select);
    sqlite3_bind_int64(d.select, 1, static_cast<sqlite3_int64>(e.b));
    if (sqlite3_step(d.select) != SQLITE_ROW) {
      return Error{d.file + ": cannot read message " + std::to_string(e.b) + " on '" + t.info.name +
                   "' (" + sqlite3_errmsg(d.db) + ")"};
    }
    const auto* p = static_cast<const char*>(sqlite3_column_blob(d.select, 0));
    const int n = sqlite3_column_bytes(d.select, 0);
    std::string bytes(p ? p : "", p ? static_cast<std::size_t>(n) : 0);
    sqlite3_reset(d.select);
    return bytes;
  }

 private:
  struct Db {
    std::string file;
    sqlite3* db = nullptr;
    sqlite3_stmt* select = nullptr;
  };
  std::vector<Db> dbs_;
};

Status SqliteBag::add_file(const std::string& file) {
  Db d;
  d.file = file;
  const int rc = sqlite3_open_v2(file.c_str(), &d.db, SQLITE_OPEN_READONLY, nullptr);
  dbs_.push_back(d);
  auto fail = [&](const std::string& what) -> Status {
    return Error{file + ": not a readable rosbag2 database (" + what + ": " +
                 sqlite3_errmsg(dbs_.back().db) + ")"};
  };
  if (rc != SQLITE_OK) return fail("open");
  sqlite3* db = dbs_.back().db;
  sqlite3_stmt* st = nullptr;
  if (sqlite3_prepare_v2(db, "SELECT id, name, type, serialization_format FROM topics", -1, &st,
                         nullptr) != SQLITE_OK) {
    return fail("topics table");
  }
  std::map<sqlite3_int64, std::size_t> by_id;
  int step = 0;
  auto text = [&](int col) {
    const auto* p = sqlite3_column_text(st, col);
    return p ? std::string(reinterpret_cast<const char*>(p)) : std::string();
  };
  while ((step = sqlite3_step(st)) == SQLITE_ROW) {
    by_id[sqlite3_column_int64(st, 0)] = topic(text(1), text(2), text(3));
  }
  sqlite3_finalize(st);
  if (step != SQLITE_DONE) return fail("topics table");
  if (sqlite3_prepare_v2(db, "SELECT id, topic_id, timestamp FROM messages", -1, &st, nullptr) !=
      SQLITE_OK) {
    return fail("messages table");
  }
  const std::size_t db_index = dbs_.size() - 1;
  while ((step = sqlite3_step(st)) == SQLITE_ROW) {
    auto it = by_id.find(sqlite3_column_int64(st, 1));
    if (it == by_id.end()) continue;  // a message of an undeclared topic
    const sqlite3_int64 stamp = sqlite3_column_int64(st, 2);
    topics_[it->second].entries.push_back(
        {static_cast<std::uint64_t>(stamp < 0 ? 0 : stamp), db_index,
         static_cast<std::uint64_t>(sqlite3_column_int64(st, 0))});
  }
  sqlite3_finalize(st);
  if (step != SQLITE_DONE) return fail("messages table");
  if (sqlite3_prepare_v2(db, "SELECT data FROM messages WHERE id = ?", -1, &dbs_.back().select,
                         nullptr) != SQLITE_OK) {
    return fail("messages table");
  }
  return {};
}

}  // namespace

Expected<std::shared_ptr<Dataset>> open_rosbag2(const std::string& path) {
  std::error_code ec;
  fs::path dir, yaml;
  std::vector<std::string> files;
  if (fs::is_directory(path, ec)) {
    dir = path;
  } else if (fs::path(path).filename() == "metadata.yaml") {
    dir = fs::path(path).parent_path();
  } else {
    files.push_back(path);  // a single .db3
  }
  if (files.empty()) {
    yaml = dir / "metadata.yaml";
    if (!fs::exists(yaml, ec)) return Error{path + ": no metadata.yaml, not a rosbag2 folder"};
    auto m = read_metadata(yaml.string());
    if (!m.ok()) return Error{m.error()};
    if (!m->compression.empty()) {
      return Error{path + ": compressed rosbag2 (" + m->compression +
                   ") is not supported; decompress it with `ros2 bag convert`"};
    }
    if (m->storage == "mcap") {
      if (m->files.size() != 1) return Error{path + ": expected one .mcap file in metadata.yaml"};
      return open_mcap((dir / m->files.front()).string());
    }
    if (m->storage != "sqlite3") {
      return Error{path + ": unsupported rosbag2 storage '" + m->storage + "'"};
    }
    for (const auto& f : m->files) files.push_back((dir / f).string());
    if (files.empty()) return Error{yaml.string() + ": lists no .db3 files"};
  }
  auto ds = std::make_shared<SqliteBag>(path);
  std::uint64_t key = 0;
  for (const auto& f : files) {
    if (!fs::exists(f, ec)) return Error{path + ": missing database file " + f};
    auto k = quick_file_key(f);
    if (!k.ok()) return Error{k.error()};
    key = key * 1099511628211ull ^ *k;
    if (auto s = ds->add_file(f); !s.ok()) return Error{s.error()};
  }
  ds->set_key(key);
  ds->done();
  return std::shared_ptr<Dataset>(ds);
}

}  // namespace agrimap::io
