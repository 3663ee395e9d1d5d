// Included from the layer below, which runs up the layers.
#pragma once
