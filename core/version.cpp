#include "version.h"

namespace seedwood {

Version version() { return Version{SEEDWOOD_VERSION_MAJOR, SEEDWOOD_VERSION_MINOR, SEEDWOOD_VERSION_PATCH}; }

}  // namespace seedwood
