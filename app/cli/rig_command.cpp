// app/cli/rig_command.cpp: `prosodb rig render|show`, the face rig's forward model from the command
// line.
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "app/cli/commands.h"
#include "app/cli/output.h"
#include "app/pipeline/rig_lookup.h"
#include "app/pipeline/rig_render.h"
#include "fitting/face_rig.h"
#include "importers/params_csv.h"

namespace prosodb::cli {

namespace {

void addRigCommand(CLI::App& app) {
    CLI::App* rig = app.add_subcommand(
        "rig", "The face rig: render parameter trajectories to markers, show a rig");
    rig->require_subcommand(1);

    struct RenderOptions {
        std::string rig = "default";
        std::string params;
        std::string output;
    };
    auto r = std::make_shared<RenderOptions>();
    CLI::App* render =
        rig->add_subcommand("render",
                            "Render a parameter CSV (time column, one column per parameter name) "
                            "through the rig's forward "
                            "model to virtual markers in a C3D or TRC file (mm, head frame)");
    render->add_option("--rig", r->rig, "Rig JSON file or 'default'")->default_val("default");
    render->add_option("--params", r->params, "Parameter CSV")->required();
    render->add_option("-o,--output", r->output, "Output .c3d or .trc")->required();
    render->callback([r] {
        const fitting::FaceRig faceRig(pipeline::loadRig(r->rig));
        const schema::ParamTrajectory trajectory = importers::readParamsCsv(r->params);
        const schema::MocapTake take = pipeline::renderTrajectory(faceRig, trajectory);
        pipeline::writeMocapFile(r->output, take);
        std::cerr << fmt::format("rendered {} frames of {} markers at {} Hz to {}\n", take.frames,
                                 take.markerCount(), formatNumber(take.frameRate, 6), r->output);
    });

    struct ShowOptions {
        std::string rig = "default";
        Format format = Format::kTable;
    };
    auto s = std::make_shared<ShowOptions>();
    CLI::App* show = rig->add_subcommand(
        "show", "List a rig's parameters with their bounds and the markers each moves");
    show->add_option("--rig", s->rig, "Rig JSON file or 'default'")->default_val("default");
    addFormatOption(*show, s->format);
    show->callback([s] {
        const fitting::FaceRig faceRig(pipeline::loadRig(s->rig));
        Eigen::VectorXd rest, moved;
        faceRig.evaluate(faceRig.rest(), rest);
        nlohmann::json rows = nlohmann::json::array();
        Table table({"k", "parameter", "lower", "upper", "markers_moved", "largest_mm"},
                    {true, false, true, true, true, true});
        for (int j = 0; j < fitting::kRigParameters; ++j) {
            fitting::RigParameters k = faceRig.rest();
            k[static_cast<std::size_t>(j)] = faceRig.upperBound(j);
            faceRig.evaluate(k, moved);
            int count = 0;
            double largest = 0;
            for (std::size_t i = 0; i < faceRig.markerCount(); ++i) {
                const double d = (moved - rest).segment<3>(static_cast<Eigen::Index>(3 * i)).norm();
                if (d > 0.1) ++count;
                largest = std::max(largest, d);
            }
            const std::string& name = fitting::rigParameterNames()[static_cast<std::size_t>(j)];
            rows.push_back({{"k", j},
                            {"parameter", name},
                            {"lower", faceRig.lowerBound(j)},
                            {"upper", faceRig.upperBound(j)},
                            {"markers_moved", count},
                            {"largest_mm", largest}});
            table.add({std::to_string(j), name, formatNumber(faceRig.lowerBound(j)),
                       formatNumber(faceRig.upperBound(j)), std::to_string(count),
                       formatNumber(largest, 3)});
        }
        if (s->format == Format::kJson)
            printJson(std::cout, {{"rig", faceRig.definition().name},
                                  {"markers", faceRig.markerCount()},
                                  {"parameters", rows}});
        else
            table.print(std::cout);
    });
}

const CommandRegistration kRig{"", 63, addRigCommand};

}  // namespace

}  // namespace prosodb::cli
