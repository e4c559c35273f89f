// The IRM in SQLite: table meta (key → value) and table entries (one row per configuration, indexed by bin).
#include "hnav/coverage/irm.hpp"

#include "hnav/core/error.hpp"

#include <sqlite3.h>

#include <cmath>
#include <filesystem>
#include <memory>

namespace hnav::coverage {

namespace {

struct DbCloser {
  void operator()(sqlite3* db) const { sqlite3_close(db); }
};
struct StatementCloser {
  void operator()(sqlite3_stmt* statement) const { sqlite3_finalize(statement); }
};
using Db = std::unique_ptr<sqlite3, DbCloser>;
using Statement = std::unique_ptr<sqlite3_stmt, StatementCloser>;

Db open(const std::string& path, int flags) {
  sqlite3* raw = nullptr;
  const int rc = sqlite3_open_v2(path.c_str(), &raw, flags, nullptr);
  Db db(raw);
  if (rc != SQLITE_OK) throw InputError(path, std::string("cannot open as SQLite: ") + sqlite3_errstr(rc));
  return db;
}

void exec(sqlite3* db, const std::string& path, const char* sql) {
  if (sqlite3_exec(db, sql, nullptr, nullptr, nullptr) != SQLITE_OK) throw InputError(path, sqlite3_errmsg(db));
}

Statement prepare(sqlite3* db, const std::string& path, const char* sql) {
  sqlite3_stmt* raw = nullptr;
  if (sqlite3_prepare_v2(db, sql, -1, &raw, nullptr) != SQLITE_OK) {
    throw InputError(path, std::string("not an IRM database: ") + sqlite3_errmsg(db));
  }
  return Statement(raw);
}

/// x, y, z, roll, pitch, yaw (ZYX) of a pose.
std::array<double, 6> toXyzRpy(const Eigen::Isometry3d& pose) {
  const Eigen::Matrix3d& r = pose.linear();
  return {pose.translation().x(), pose.translation().y(), pose.translation().z(), std::atan2(r(2, 1), r(2, 2)),
          std::asin(std::clamp(-r(2, 0), -1.0, 1.0)), std::atan2(r(1, 0), r(0, 0))};
}

Eigen::Isometry3d fromXyzRpy(const std::array<double, 6>& v) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  pose.linear() = (Eigen::AngleAxisd(v[5], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(v[4], Eigen::Vector3d::UnitY()) *
                   Eigen::AngleAxisd(v[3], Eigen::Vector3d::UnitX()))
                      .toRotationMatrix();
  return pose;
}

}  // namespace

void InverseReachabilityMap::save(const std::string& path) const {
  const std::string temporary = path + ".tmp";
  std::filesystem::remove(temporary);
  try {
    Db db = open(temporary, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
    exec(db.get(), temporary,
         "BEGIN; CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);"
         "CREATE TABLE entries(roll_bin INTEGER, pitch_bin INTEGER, z_bin INTEGER, x REAL, y REAL, z REAL,"
         " roll REAL, pitch REAL, yaw REAL, joints TEXT, cost REAL, c_w REAL, dt REAL, power REAL, ratio REAL);"
         "CREATE INDEX entries_bin ON entries(roll_bin, pitch_bin, z_bin);");
    const nlohmann::json meta = {{"format", "hnav-irm-1"}, {"robot", robot_},      {"camera_link", camera_link_},
                                 {"joint_names", joint_names_}, {"roll_bin", roll_bin_}, {"pitch_bin", pitch_bin_},
                                 {"z_bin", z_bin_}};
    Statement put = prepare(db.get(), temporary, "INSERT INTO meta VALUES(?, ?)");
    for (const auto& [key, value] : meta.items()) {
      const std::string text = value.dump();
      sqlite3_bind_text(put.get(), 1, key.c_str(), -1, SQLITE_TRANSIENT);
      sqlite3_bind_text(put.get(), 2, text.c_str(), -1, SQLITE_TRANSIENT);
      if (sqlite3_step(put.get()) != SQLITE_DONE) throw InputError(temporary, sqlite3_errmsg(db.get()));
      sqlite3_reset(put.get());
    }
    Statement row = prepare(db.get(), temporary, "INSERT INTO entries VALUES(?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)");
    for (const auto& [bin, entries] : bins_) {
      for (const IrmEntry& entry : entries) {
        for (int i = 0; i < 3; ++i) sqlite3_bind_int(row.get(), i + 1, bin[static_cast<std::size_t>(i)]);
        const std::array<double, 6> pose = toXyzRpy(entry.base_in_camera);
        for (int i = 0; i < 6; ++i) sqlite3_bind_double(row.get(), i + 4, pose[static_cast<std::size_t>(i)]);
        const std::string joints = nlohmann::json(std::vector<double>(entry.q.begin(), entry.q.end())).dump();
        sqlite3_bind_text(row.get(), 10, joints.c_str(), -1, SQLITE_TRANSIENT);
        const double costs[] = {entry.cost.total, entry.cost.c_w, entry.cost.dt, entry.cost.power,
                                entry.cost.weight_ratio};
        for (int i = 0; i < 5; ++i) sqlite3_bind_double(row.get(), i + 11, costs[i]);
        if (sqlite3_step(row.get()) != SQLITE_DONE) throw InputError(temporary, sqlite3_errmsg(db.get()));
        sqlite3_reset(row.get());
      }
    }
    exec(db.get(), temporary, "COMMIT;");
  } catch (const InputError& e) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw InputError(path, "cannot write the IRM: " + e.detail());
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::filesystem::remove(temporary, error);
    throw InputError(path, "cannot write the IRM: the file cannot be replaced");
  }
}

InverseReachabilityMap InverseReachabilityMap::load(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw InputError(path, "no such file");
  Db db = open(path, SQLITE_OPEN_READONLY);
  InverseReachabilityMap map;
  nlohmann::json meta = nlohmann::json::object();
  Statement get = prepare(db.get(), path, "SELECT key, value FROM meta");
  while (sqlite3_step(get.get()) == SQLITE_ROW) {
    const auto* key = reinterpret_cast<const char*>(sqlite3_column_text(get.get(), 0));
    const auto* value = reinterpret_cast<const char*>(sqlite3_column_text(get.get(), 1));
    if (key == nullptr || value == nullptr) throw InputError(path, "meta holds a NULL key or value");
    meta[key] = nlohmann::json::parse(value, nullptr, false);
  }
  try {
    if (meta.value("format", nlohmann::json()) != "hnav-irm-1") throw InputError(path, "not an hnav IRM (format)");
    map.robot_ = meta.at("robot").get<std::string>();
    map.camera_link_ = meta.at("camera_link").get<std::string>();
    map.joint_names_ = meta.at("joint_names").get<std::vector<std::string>>();
    map.roll_bin_ = meta.at("roll_bin").get<double>();
    map.pitch_bin_ = meta.at("pitch_bin").get<double>();
    map.z_bin_ = meta.at("z_bin").get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path, std::string("meta: ") + e.what());
  }
  for (const double width : {map.roll_bin_, map.pitch_bin_, map.z_bin_}) {
    if (!(width > 0) || !std::isfinite(width)) throw InputError(path, "meta: bin widths must be finite and > 0");
  }
  Statement rows = prepare(db.get(), path, "SELECT * FROM entries ORDER BY roll_bin, pitch_bin, z_bin, cost");
  int rc = 0;
  while ((rc = sqlite3_step(rows.get())) == SQLITE_ROW) {
    IrmEntry entry;
    std::array<double, 6> pose{};
    for (int i = 0; i < 6; ++i) pose[static_cast<std::size_t>(i)] = sqlite3_column_double(rows.get(), i + 3);
    entry.base_in_camera = fromXyzRpy(pose);
    const auto* joints = reinterpret_cast<const char*>(sqlite3_column_text(rows.get(), 9));
    const nlohmann::json values = nlohmann::json::parse(joints != nullptr ? joints : "", nullptr, false);
    if (!values.is_array() || values.size() != map.joint_names_.size()) {
      throw InputError(path, "an entry's joints are not an array of " + std::to_string(map.joint_names_.size()) +
                                 " numbers");
    }
    entry.q.resize(static_cast<Eigen::Index>(values.size()));
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (!values[i].is_number()) throw InputError(path, "an entry's joint value is not a number");
      entry.q[static_cast<Eigen::Index>(i)] = values[i].get<double>();
    }
    entry.cost = {sqlite3_column_double(rows.get(), 14), sqlite3_column_double(rows.get(), 11),
                  sqlite3_column_double(rows.get(), 12), sqlite3_column_double(rows.get(), 13),
                  sqlite3_column_double(rows.get(), 10)};
    const bool finite = std::all_of(pose.begin(), pose.end(), [](double v) { return std::isfinite(v); }) &&
                        entry.q.allFinite() && std::isfinite(entry.cost.total);
    if (!finite) throw InputError(path, "an entry holds a non-finite value");
    const Bin bin{sqlite3_column_int(rows.get(), 0), sqlite3_column_int(rows.get(), 1),
                  sqlite3_column_int(rows.get(), 2)};
    map.bins_[bin].push_back(std::move(entry));
  }
  if (rc != SQLITE_DONE) throw InputError(path, std::string("reading entries: ") + sqlite3_errmsg(db.get()));
  return map;
}

}  // namespace hnav::coverage
