#include "study/failure.h"

#include "io/folder_lock.h"
#include "io/interrupt.h"
#include "io/output_file.h"
#include "numeric/integrator.h"
#include "numeric/jit/compiled_system.h"
#include "parallel/cluster.h"
#include "parallel/grid.h"
#include "symbolic/analysis/analysis.h"
#include "symbolic/engine/derivation.h"
#include "symbolic/spec/spec.h"

#include <filesystem>
#include <new>

namespace secular {

namespace {

bool integration_failed(const std::exception_ptr& cause) {
    if (!cause) return false;
    try {
        std::rethrow_exception(cause);
    } catch (const numeric::IntegrationError&) {
        return true;
    } catch (...) {
        return false;
    }
}

}  // namespace

Failure classify(const std::exception_ptr& error, const std::string& context) {
    const std::string where = context.empty() ? "" : context + ": ";
    try {
        std::rethrow_exception(error);
    } catch (const io::Interrupted& e) {
        return {e.exit_status(), e.what()};  // 130 for SIGINT, 143 for SIGTERM
    } catch (const parallel::FollowRoot&) {
        return {ok, ""};  // a rank other than 0 done with its points: rank 0 reports (main() takes its status)
    } catch (const parallel::PointFailed& e) {
        // A point of a grid (parallel/grid.h), named by its index, its place on a map's axes and
        // under MPI its rank. Computed in this process, the point's own exception says what
        // failed (an integration: a numerical failure); from another rank its message does.
        return {internal_failure, where + (integration_failed(e.cause()) ? "numerical failure: " : "") + e.what()};
    } catch (const parallel::RankFailed& e) {
        return {internal_failure, where + e.what()};
    } catch (const io::FolderBusy& e) {
        return {bad_input, e.what()};
    } catch (const io::WriteError& e) {
        return {internal_failure, where + e.what()};  // "cannot write FILE: reason": no bug of ours
    } catch (const InputError& e) {
        return {bad_input, e.what()};  // already "file:line:col: message"
    } catch (const TongueError& e) {
        // The place of the spec's analysis.tongue entry, when the spec came from a file.
        const std::string place = e.where().file.empty() ? where : e.where().str() + ": ";
        return {bad_input, place + "cannot analyse: " + e.what()};
    } catch (const ExpansionError& e) {
        // The place of the equation or leading entry it comes from, when the engine knows it.
        const std::string place = e.where().file.empty() ? where : e.where().str() + ": ";
        return {bad_input, place + "cannot expand: " + e.what()};
    } catch (const EngineError& e) {
        return {internal_failure, "internal error: " + where + e.what()};
    } catch (const numeric::IntegrationError& e) {
        // Not a bug: the solution blew up, the problem is stiff, ... (what() has the time).
        return {internal_failure, where + "numerical failure: " + e.what()};
    } catch (const std::filesystem::filesystem_error& e) {
        // An output folder that cannot be made, a file that cannot be moved into place: no bug of ours.
        return {internal_failure, where + "cannot write: " + e.what()};
    } catch (const std::bad_alloc&) {
        return {internal_failure, where + "out of memory (std::bad_alloc): the input asks for more than this machine has"};
    } catch (const numeric::CompileError& e) {
        return {internal_failure, where + "cannot compile the generated code: " + e.what()};
    } catch (const std::exception& e) {
        return {internal_failure, "internal error: " + where + e.what()};
    } catch (...) {
        return {internal_failure, "internal error: " + where + "unknown exception"};
    }
}

}  // namespace secular
