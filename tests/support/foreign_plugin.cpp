// A transport module that claims another build's identity: the loader must refuse it before
// calling anything else in it. Built with YARD_PLUGIN_BUILD_ID="another-build".
#include <memory>
#include <stdexcept>

#include "yard/transport/plugin.hpp"

namespace {

std::unique_ptr<yard::transport::Bus> never_called(const yard::transport::BusOptions&) {
  throw std::logic_error("a module of another build was asked for a participant");
}

}  // namespace

YARDMESH_TRANSPORT_PLUGIN(never_called)
