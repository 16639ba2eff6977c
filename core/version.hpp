#pragma once
#define SIEVELAB_VERSION_STRING "0.1.0"
