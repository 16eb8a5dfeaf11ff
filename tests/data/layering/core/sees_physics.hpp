// a layering violation the check must report: core seeing physics
#include "physics/arena.hpp"
