#pragma once
// Whether a checkpoint may be used by this run: the reason it may not, or "" when it may.
#include <string>

#include "checkpoint/checkpoint.hpp"

namespace stemsim {

/// `--resume`: the same version, the same scenario (content hash) and the same model size.
std::string resume_refusal(const CheckpointHeader& saved, const CheckpointHeader& now);

/// `--from`: the same version and the same stems (fingerprint and sizes); the scenario and its
/// machine may differ.
std::string from_refusal(const CheckpointHeader& saved, const CheckpointHeader& now);

}  // namespace stemsim
