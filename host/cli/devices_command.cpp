// `ssao devices`: the OpenCL platforms and devices, with the capabilities the effect uses.
#include <iostream>
#include <vector>

#include "commands.hpp"
#include "options.hpp"
#include "ssao/device.hpp"
#include "ssao/error.hpp"

namespace ssao::cli {

int devicesCommand(const Args& args) {
  if (args.size() == 1 && (args[0] == "-h" || args[0] == "--help")) {
    std::cout << kDevicesUsage;
    return 0;
  }
  if (!args.empty()) throw UsageError("devices takes no arguments");
  // No OpenCL platform at all is worth saying, not an error: the reference still runs.
  std::vector<DeviceInfo> devices;
  try {
    devices = listDevices();
  } catch (const Error& e) {
    std::cout << e.what() << "\n";
  }
  for (const DeviceInfo& d : devices) {
    std::cout << d.platform << " / " << d.name << "\n"
              << "  type " << d.type << ", " << d.version << ", driver " << d.driver_version << ", "
              << d.c_version << "\n"
              << "  compute units " << d.compute_units << ", max work-group "
              << d.max_work_group_size << ", global memory " << (d.global_mem_bytes >> 20)
              << " MiB, max buffer " << (d.max_alloc_bytes >> 20) << " MiB, images "
              << (d.image_support ? "yes" : "no") << "\n";
  }
  std::cout << "reference (scalar C++, always available: --device reference)\n";
  return 0;
}

}  // namespace ssao::cli
