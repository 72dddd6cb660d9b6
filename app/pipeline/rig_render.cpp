// app/pipeline/rig_render.cpp: forward rendering and file output of marker takes.
#include "app/pipeline/rig_render.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "importers/c3d_writer.h"
#include "importers/trc_file.h"
#include "schema/error.h"

namespace prosodb::pipeline {

schema::MocapTake renderTrajectory(const fitting::FaceRig& rig,
                                   const schema::ParamTrajectory& trajectory) {
    const std::size_t rows = trajectory.times.size();
    if (rows == 0 || trajectory.values.size() != rows)
        throw schema::Error(schema::ErrorKind::kInvalidArgument, "rig render",
                            "no parameter rows to render");
    double rate = 120.0;
    if (rows > 1) {
        const double step =
            (trajectory.times.back() - trajectory.times.front()) / static_cast<double>(rows - 1);
        for (std::size_t r = 1; r < rows; ++r)
            if (std::abs(trajectory.times[r] - trajectory.times[r - 1] - step) > 0.01 * step)
                throw schema::Error(schema::ErrorKind::kInvalidArgument, "rig render",
                                    "row " + std::to_string(r + 1) +
                                        ": times are not evenly spaced (one frame rate per take)");
        rate = 1.0 / step;
    }
    schema::MocapTake take;
    take.name = rig.definition().name;
    take.frameRate = rate;
    take.frames = static_cast<std::int64_t>(rows);
    take.audioOffset = trajectory.times.front();
    take.markerNames = rig.markerNames();
    const std::size_t m = rig.markerCount();
    take.positions.resize(rows * m * 3);
    take.valid.assign(rows * m, 1);
    Eigen::VectorXd p;
    for (std::size_t r = 0; r < rows; ++r) {
        rig.evaluate(trajectory.values[r], p);
        for (std::size_t i = 0; i < 3 * m; ++i)
            take.positions[r * m * 3 + i] = static_cast<float>(p[static_cast<Eigen::Index>(i)]);
    }
    return take;
}

void writeMocapFile(const std::filesystem::path& file, const schema::MocapTake& take) {
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    const std::size_t samples = static_cast<std::size_t>(take.frames) * take.markerCount();
    if (ext == ".c3d") {
        importers::C3dData data;
        data.frameRate = take.frameRate;
        data.frames = take.frames;
        data.labels = take.markerNames;
        data.descriptions.assign(take.markerCount(), "");
        data.positions = take.positions;
        data.valid = take.valid;
        data.residuals.assign(samples, 0.0f);
        data.cameraMasks.assign(samples, 0);
        for (std::size_t s = 0; s < samples; ++s) {
            if (take.valid[s]) continue;
            data.residuals[s] = -1.0f;
            std::fill_n(data.positions.begin() + static_cast<std::ptrdiff_t>(3 * s), 3, 0.0f);
        }
        importers::writeC3d(file, data);
    } else if (ext == ".trc") {
        importers::TrcData data;
        data.dataRate = data.cameraRate = take.frameRate;
        data.markers = take.markerNames;
        data.frames = take.frames;
        data.positions = take.positions;
        data.valid = take.valid;
        for (std::size_t s = 0; s < samples; ++s)
            if (!take.valid[s])
                std::fill_n(data.positions.begin() + static_cast<std::ptrdiff_t>(3 * s), 3, 0.0f);
        importers::writeTrc(file, data);
    } else {
        throw schema::Error(schema::ErrorKind::kInvalidArgument, file.string(),
                            "the output must end in .c3d or .trc");
    }
}

}  // namespace prosodb::pipeline
