// Reads the Rh-1 geometry and inertias from the compiled MJCF into lag's model types.
#pragma once
