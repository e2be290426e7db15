#include "yard/transport/builtin.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "yard/transport/plugin.hpp"

namespace yard::transport {
namespace {

/// Where yardmesh-transport-NAME.so may be, in this order: each folder of
/// $YARD_TRANSPORT_PLUGIN_DIR (colon separated); yardmesh/ beside the shared library this
/// code is linked into, when that is not the executable (a vehicle's libyardmesh-agent.so in
/// PREFIX/LIBDIR); ../LIBDIR/yardmesh from the running executable (the installed layout)
/// and ../lib/yardmesh (the build tree's, for executables one folder deep); this build
/// tree; the configured prefix.
std::vector<std::filesystem::path> plugin_folders() {
  std::vector<std::filesystem::path> folders;
  if (const char* list = std::getenv("YARD_TRANSPORT_PLUGIN_DIR"); list != nullptr) {
    const std::string text = list;
    for (std::size_t start = 0; start <= text.size();) {
      const std::size_t end = std::min(text.find(':', start), text.size());
      if (end > start) folders.emplace_back(text.substr(start, end - start));
      start = end + 1;
    }
  }
  std::error_code no_executable;
  const auto executable = std::filesystem::read_symlink("/proc/self/exe", no_executable);
  Dl_info self{};
  if (dladdr(reinterpret_cast<void*>(&plugin_folders), &self) != 0 && self.dli_fname != nullptr) {
    std::error_code unresolved;
    const auto object = std::filesystem::canonical(self.dli_fname, unresolved);
    if (!unresolved && (no_executable || object != executable)) folders.push_back(object.parent_path() / "yardmesh");
  }
  if (!no_executable) {
    const auto above = executable.parent_path().parent_path();
    folders.push_back(above / YARD_PLUGIN_RELATIVE_DIR);
    if (std::filesystem::path(YARD_PLUGIN_RELATIVE_DIR) != "lib/yardmesh") folders.push_back(above / "lib" / "yardmesh");
  }
  folders.emplace_back(YARD_PLUGIN_BUILD_DIR);
  folders.emplace_back(YARD_PLUGIN_INSTALL_DIR);
  return folders;
}

/// A loaded module's factory. Modules are never unloaded: DDS vendors leave threads and
/// exit handlers behind that run the module's code until the process ends.
using Factory = yardmesh_transport_make_bus_fn;

template <typename Function>
Function entry_point(void* handle, const char* name) {
  // dlsym returns an object pointer; POSIX guarantees it converts to a function pointer.
  return reinterpret_cast<Function>(dlsym(handle, name));
}

Factory open_module(const std::filesystem::path& path) {
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* reason = dlerror();
    throw TransportError("[yard::transport] cannot load " + path.string() + ": " + (reason ? reason : "unknown"));
  }
  const auto interface = entry_point<yardmesh_transport_interface_fn>(handle, "yardmesh_transport_interface");
  const auto build = entry_point<yardmesh_transport_build_fn>(handle, "yardmesh_transport_build");
  const auto make = entry_point<yardmesh_transport_make_bus_fn>(handle, "yardmesh_transport_make_bus");
  std::string refusal;
  if (interface == nullptr || build == nullptr || make == nullptr) {
    refusal = " is not a yardmesh transport plugin";
  } else if (interface() != kPluginInterface || std::strcmp(build(), this_build_identity()) != 0) {
    refusal = std::string(" is from another build (") + build() + ", this is " + this_build_identity() +
              "); install both from one build or point YARD_TRANSPORT_PLUGIN_DIR at this build's modules";
  }
  if (!refusal.empty()) {
    // Nothing of it has run beyond its static initialisers, so it can go again.
    dlclose(handle);
    throw TransportError("[yard::transport] " + path.string() + refusal);
  }
  return make;
}

Factory load(const std::string& name) {
  static std::mutex mutex;
  static std::map<std::string, Factory> loaded;
  std::lock_guard lock(mutex);
  if (auto it = loaded.find(name); it != loaded.end()) return it->second;
  const std::string file = "yardmesh-transport-" + name + ".so";
  std::string searched;
  for (const auto& folder : plugin_folders()) {
    const auto path = folder / file;
    std::error_code unreadable;
    if (std::filesystem::is_regular_file(path, unreadable))
      return loaded.emplace(name, open_module(path)).first->second;
    searched += (searched.empty() ? "" : ", ") + folder.string();
  }
  throw TransportError("[yard::transport] transport [" + name + "] was built, but its module " + file +
                       " is in none of: " + searched + " (set YARD_TRANSPORT_PLUGIN_DIR to its folder)");
}

void register_plugin(const std::string& name) {
  register_transport(
      name,
      [name](const BusOptions& options) {
        const Factory make = load(name);
        std::array<char, 1024> error{};
        Bus* bus = make(&options, error.data(), error.size());
        if (bus == nullptr) throw TransportError(error.data());
        return std::unique_ptr<Bus>(bus);
      },
      TransportFeatures{true, false});
}

}  // namespace

void register_builtin_transports() {
  static std::once_flag once;
  std::call_once(once, [] {
#ifdef YARD_WITH_CYCLONEDDS
    register_plugin("cyclonedds");
#endif
#ifdef YARD_WITH_FASTDDS
    register_plugin("fastdds");
#endif
  });
}

}  // namespace yard::transport
