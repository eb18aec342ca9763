#pragma once
/// The one walk over a TerrLab recording (record.mcap): every sample of a TerrLab topic, in the reader's
/// order (log time, file order for equal times), with its topic. Evaluation, the report data, replay and
/// `terrlab sensor residuals` all read recordings through it.
#include <filesystem>
#include <functional>

#include "common/dds/topics.h"
#include "common/mcap/reader.h"

namespace terrlab::dds {

/// Called for each recorded sample of a TerrLab topic; decode it with dds::deserialize(topic, ...).
using RecordedSampleFn = std::function<void(const TopicInfo& topic, const mcap::Message& message)>;
/// Called once for each channel whose topic is not a TerrLab topic (its messages are skipped).
using SkippedChannelFn = std::function<void(const mcap::Channel& channel)>;

/// Walks an open recording. A TerrLab topic recorded in another encoding than CDR cannot be decoded:
/// std::runtime_error naming the channel, before any sample is passed on.
void for_each_recorded_sample(const mcap::Reader& reader, const RecordedSampleFn& fn,
                              const SkippedChannelFn& on_skipped = {});
/// Opens the file and walks it; throws what mcap::Reader throws (naming the file), and as above.
void for_each_recorded_sample(const std::filesystem::path& record, const RecordedSampleFn& fn,
                              const SkippedChannelFn& on_skipped = {});

}  // namespace terrlab::dds
