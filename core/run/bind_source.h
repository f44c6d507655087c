// The frames a run reads: each pipeline input bound to a dataset stream, honouring the run's
// stream choices (`RunSpec::streams`), else the first stream of the input's type.
#pragma once

#include <map>
#include <memory>
#include <string>

#include "io/dataset.h"
#include "model/expected.h"
#include "pipeline/frame_source.h"
#include "pipeline/pipeline.h"

namespace agrimap::run {

// A pipeline without inputs (a simulator) reads no recording: one empty frame drives its
// batch steps, and `dataset` may be null. Otherwise `dataset` is required ("pipeline 'ID'
// needs an input file") and io::make_frame_source binds the streams; a choice naming a
// missing stream or input is its error.
Expected<std::shared_ptr<pipeline::FrameSource>> bind_source(
    const pipeline::PipelineDef& def, std::shared_ptr<io::Dataset> dataset,
    const std::map<std::string, std::string>& streams);

}  // namespace agrimap::run
