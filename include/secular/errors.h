// The errors secular's C++ library throws, and the exit status and message the `secular`
// program gives each (design.md: 0 fine, 1 findings, 2 input the user must change, 3 an
// internal or numerical failure).
//
//   InputError              2   a bad spec or option; what() is "file:line:col: message", where()
//   ExpansionError          2   the spec asks what the expansion cannot do; where() its entry
//   TongueError             2   an analysis.tongue request that cannot be analysed
//   io::FolderBusy          2   an output folder another run holds
//   EngineError             3   an internal failure or a self-check of the engine that did not pass
//   numeric::IntegrationError 3 an integration that failed (method(), t(), reason())
//   numeric::CompileError   3   the run-time compilation of the generated code failed
//   io::WriteError          3   an output file that cannot be written
//   io::Interrupted         128 + signal (SIGINT, SIGTERM)
//
// classify(std::current_exception(), context) gives the same {status, message} as `secular`
// prints, so that a program can report as the tool does:
//
//     } catch (...) {
//         const secular::Failure f = secular::classify(std::current_exception(), spec_path);
//         std::cerr << f.message << '\n';
//         return f.status;
//     }
#pragma once

#include "io/folder_lock.h"
#include "io/interrupt.h"
#include "io/output_file.h"
#include "numeric/integrator.h"
#include "numeric/jit/compiled_system.h"
#include "study/failure.h"
#include "symbolic/analysis/analysis.h"
#include "symbolic/engine/derivation.h"
#include "symbolic/spec/spec.h"
