#include "experiment/export_command.h"
