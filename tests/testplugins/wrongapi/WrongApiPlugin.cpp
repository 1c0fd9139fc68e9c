#include "WrongApiPlugin.h"
