#include "experiment/report_html.h"
