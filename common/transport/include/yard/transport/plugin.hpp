#pragma once
/// The entry points of a transport plugin: a DDS backend built as a module of its own
/// (yardmesh-transport-NAME.so, in lib/yardmesh) that yard::transports loads only when a
/// process chooses that vendor, so a process maps one vendor's libraries and not both (the
/// way ROS 2 loads its rmw implementations).
///
/// Objects cross the boundary as C++ (BusOptions in, Bus out), which is only sound between
/// the loader and modules of one build: each side carries the build's identity, and the
/// loader refuses a module with another.

#include <cstddef>
#include <cstdio>
#include <exception>

#include "yard/transport/registry.hpp"

#ifndef YARD_PLUGIN_BUILD_ID
#error "YARD_PLUGIN_BUILD_ID must be defined by the build (CMake sets it per build tree)"
#endif

namespace yard::transport {

/// Bumped whenever the plugin entry points change meaning.
inline constexpr int kPluginInterface = 1;

/// The identity of the build this translation unit belongs to, as a NUL-terminated string
/// with static storage.
inline const char* this_build_identity() {
  return YARD_PLUGIN_BUILD_ID;
}

}  // namespace yard::transport

extern "C" {
/// `yardmesh_transport_interface`: kPluginInterface of the module.
using yardmesh_transport_interface_fn = int (*)();
/// `yardmesh_transport_build`: this_build_identity() of the module.
using yardmesh_transport_build_fn = const char* (*)();
/// `yardmesh_transport_make_bus`: a new participant, owned by the caller (delete it through
/// Bus's virtual destructor), or null with the reason written to `error` (NUL-terminated,
/// at most `error_size` bytes), so that no exception crosses the module boundary.
/// Thread-safe as far as the backend's own constructor is.
using yardmesh_transport_make_bus_fn = yard::transport::Bus* (*)(const yard::transport::BusOptions* options,
                                                                 char* error, std::size_t error_size);
}

/// Defines a plugin's three entry points around `factory` (BusOptions -> unique_ptr<Bus>).
#define YARDMESH_TRANSPORT_PLUGIN(factory)                                                             \
  extern "C" __attribute__((visibility("default"))) int yardmesh_transport_interface() {               \
    return yard::transport::kPluginInterface;                                                          \
  }                                                                                                    \
  extern "C" __attribute__((visibility("default"))) const char* yardmesh_transport_build() {           \
    return yard::transport::this_build_identity();                                                     \
  }                                                                                                    \
  extern "C" __attribute__((visibility("default"))) yard::transport::Bus* yardmesh_transport_make_bus( \
      const yard::transport::BusOptions* options, char* error, std::size_t error_size) {               \
    try {                                                                                              \
      return factory(*options).release();                                                              \
    } catch (const std::exception& e) {                                                                \
      std::snprintf(error, error_size, "%s", e.what());                                                \
    } catch (...) {                                                                                    \
      std::snprintf(error, error_size, "unknown error");                                               \
    }                                                                                                  \
    return nullptr;                                                                                    \
  }
