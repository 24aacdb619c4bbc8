// rl/sdk.hpp — the header-only C++ SDK for rlhost plugins. Include this one.
#pragma once

#include <rl/plugin.h>

#include <rl/sdk/error.hpp>
#include <rl/sdk/host.hpp>
#include <rl/sdk/params.hpp>
#include <rl/sdk/plugin.hpp>
#include <rl/sdk/random.hpp>
#include <rl/sdk/schema.hpp>
#include <rl/sdk/serialize.hpp>
#include <rl/sdk/space.hpp>
#include <rl/sdk/streams.hpp>
