// SPDX-License-Identifier: Apache-2.0
#pragma once
// The reasoning flags shared by `parse`, `relevance`, `run` and `eval`:
// --backend, --llm-url, --llm-model, --temperature, --llm-timeout, --llm-mode, --reasoning-cache,
// --knowledge-dir.
#include <CLI/CLI.hpp>

#include "ssr/reasoning/reasoner.hpp"

namespace ssr::cli {

/// Binds the flags to `options`, which must outlive parsing (keep it in the command's args).
void add_reasoning_flags(CLI::App& cmd, reasoning::ReasoningOptions& options);

}  // namespace ssr::cli
