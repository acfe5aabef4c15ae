/// @file
/// Symbol visibility: tessera's libraries are built with hidden visibility;
/// only what is marked TESSERA_API is exported from the shared libraries.
#pragma once

#if defined(__GNUC__) || defined(__clang__)
#define TESSERA_API __attribute__((visibility("default")))
#else
#define TESSERA_API
#endif
