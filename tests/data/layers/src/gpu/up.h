// A gpu header that includes one of render: the include the check must refuse.
#pragma once
#include "render/down.h"
