// A plugin with the right API version whose types have other layouts: refused by the
// registry before its factory runs.
#include "pipeline/plugin_api.h"

AGRIMAP_PLUGIN_EXPORT int agrimap_plugin_api_version() { return AGRIMAP_PLUGIN_API_VERSION; }
AGRIMAP_PLUGIN_EXPORT unsigned long long agrimap_plugin_abi() {
  return agrimap::pipeline::abi_signature() + 1;
}
AGRIMAP_PLUGIN_EXPORT agrimap::pipeline::Plugin* agrimap_plugin_create() { return nullptr; }
