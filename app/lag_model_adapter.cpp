#include "app/lag_model_adapter.hpp"
