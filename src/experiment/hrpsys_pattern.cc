#include "experiment/hrpsys_pattern.h"
