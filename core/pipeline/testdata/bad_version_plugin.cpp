// A plugin built against a future API version: the registry must refuse it.
#include "pipeline/plugin_api.h"

AGRIMAP_PLUGIN_EXPORT int agrimap_plugin_api_version() { return AGRIMAP_PLUGIN_API_VERSION + 1; }
AGRIMAP_PLUGIN_EXPORT agrimap::pipeline::Plugin* agrimap_plugin_create() { return nullptr; }
