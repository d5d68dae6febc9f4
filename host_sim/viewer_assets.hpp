#pragma once
// The viewer page's files (host_sim/viewer/), embedded in imu-sim at build time by
// toolchain/embed_files.cmake, so that `imu-sim view` serves the page without the source tree.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace imu_sim::viewer {

/// The bytes of a page file by its path below host_sim/viewer/ ("index.html",
/// "vendor/three.module.min.js"); nullopt for any other name.
std::optional<std::string_view> find_file(const std::string& name);

/// Every embedded file's name.
std::vector<std::string> file_names();

} // namespace imu_sim::viewer
