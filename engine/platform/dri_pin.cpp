#include "platform/dri_pin.hpp"

#include <dlfcn.h>
#include <link.h>

#include <cstring>

namespace cg::platform {

void pin_dri_drivers() {
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void*) {
        if (info->dlpi_name && std::strstr(info->dlpi_name, "/dri/"))
          dlopen(info->dlpi_name, RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);  // never closed
        return 0;
      },
      nullptr);
}

}  // namespace cg::platform
