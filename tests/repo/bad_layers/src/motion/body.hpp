#pragma once
#include "core/vec3.hpp"
