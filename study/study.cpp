#include "study/study.h"

#include "io/digest.h"
#include "parallel/cluster.h"
#include "symbolic/engine/multiple_scales.h"

#include <optional>

namespace secular {

struct Study::State {
    Spec spec;
    StudyOptions options;
    std::optional<Derivation> derivation;
    std::optional<Analysis> analysis;
    std::optional<PredictedOrder> predicted;
    std::optional<codegen::Model> model;
    std::optional<numeric::CompiledSystem> compiled;
};

Study Study::load(const std::filesystem::path& spec_file, const StudyOptions& options) {
    return from_spec(load_spec(spec_file), options);
}

Study Study::from_spec(Spec spec, const StudyOptions& options) {
    Study s;
    s.state_ = std::make_shared<State>();
    s.state_->spec = std::move(spec);
    s.state_->options = options;
    return s;
}

const Spec& Study::spec() const { return state_->spec; }

const StudyOptions& Study::options() const { return state_->options; }

const Derivation& Study::derivation() const {
    if (!state_->derivation) state_->derivation = derive(state_->spec, state_->options.derive);
    return *state_->derivation;
}

const Analysis& Study::analysis() const {
    if (!state_->analysis) state_->analysis = analyze(state_->spec, derivation(), state_->options.analyze);
    return *state_->analysis;
}

const PredictedOrder& Study::predicted_order() const {
    if (!state_->predicted) state_->predicted = predict_error_order(state_->spec, derivation(), state_->options.derive);
    return *state_->predicted;
}

const codegen::Model& Study::model() const {
    if (!state_->model) state_->model = codegen::build_model(state_->spec, derivation());
    return *state_->model;
}

const numeric::CompiledSystem& Study::compiled() const {
    if (!state_->compiled) {
        state_->compiled = numeric::CompiledSystem::load(state_->spec, [this] { return model(); }, state_->options.compile);
    }
    return *state_->compiled;
}

const numeric::CompiledSystem& Study::compiled_once() const {
    const parallel::Cluster* cluster = state_->options.cluster;
    if (cluster == nullptr || cluster->size() <= 1 || has_compiled()) return compiled();
    cluster->root_first([this] { (void)compiled(); }, io::sha256_hex(state_->spec.text));
    return compiled();
}

bool Study::has_compiled() const { return state_->compiled.has_value(); }

}  // namespace secular
