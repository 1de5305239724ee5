// `secular verify`: dispatches each claim to the check of its kind (verify_*.cpp).
#include "verify/verify.h"

#include "verify/internal.h"

#include <functional>
#include <map>
#include <stdexcept>

namespace secular {

std::string_view to_string(Verdict verdict) {
    switch (verdict) {
        case Verdict::holds: return "holds";
        case Verdict::equivalent: return "equivalent";
        case Verdict::fails: return "fails";
        case Verdict::holds_uncertified: return "holds_uncertified";
        case Verdict::equivalent_uncertified: return "equivalent_uncertified";
    }
    return "fails";  // not reached: every enumerator is above
}


namespace {

using namespace verify_detail;

const std::map<std::string, std::function<ClaimVerdict(Context&)>>& checks() {
    static const std::map<std::string, std::function<ClaimVerdict(Context&)>> table{
        {"amplitude_equation", check_amplitude_equation},
        {"change_of_variables", check_change_of_variables},
        {"identity", check_identity},
        {"conserved", check_conserved},
        {"lagrangian", check_lagrangian},
        {"lagrangian_quantity", check_lagrangian_quantity},
        {"solution", check_solution},
        {"fixed_point", check_fixed_point},
        {"linearisation", check_linearisation},
        {"eigenvalue", check_eigenvalue},
        {"tongue", check_tongue},
        {"taylor", check_taylor},
        {"potential", check_potential},
        {"full_equations", check_full_equations},
        {"equations_of_motion", check_equations_of_motion},
        {"expansion", check_expansion},
        {"order_equation", check_order_equation},
        {"energy_rate", check_energy_rate},
        {"average", check_average},
        {"value", check_value},
        {"trajectory", check_trajectory},
        {"sign", check_sign},
        {"implication", check_implication},
        {"extremum", check_extremum},
        {"correction", check_correction},
        {"rotor_rate", check_rotor_rate},
        {"reconstruction", check_reconstruction},
        {"stability", check_stability},
        {"frequency_response", check_frequency_response},
        {"limit_cycle", check_limit_cycle},
    };
    return table;
}

}  // namespace

ClaimVerdict verify_claim(const Spec& spec, const Derivation& derivation, const Analysis& analysis, const Claim& claim,
                          const VerifyOptions& options) {
    (void)options;
    auto it = checks().find(claim.kind);
    if (it == checks().end()) throw InputError(claim.location, "claim " + claim.label + ": unknown kind '" + claim.kind + "'");
    Context context(spec, derivation, analysis, claim);
    try {
        return it->second(context);
    } catch (const ClaimMismatch& m) {
        return make_verdict(context, Verdict::fails, "", "", m.what());
    } catch (const InputError&) {
        throw;
    } catch (const ExpansionError&) {
        throw;
    } catch (const std::domain_error& e) {
        // GiNaC's pole_error ("power::eval(): division by zero") and numeric division by zero
        // (an overflow_error, below): the claim's own expressions divide by zero at its point
        // or definitions (a typo such as A = R-exp(I*phi)): it does not hold as stated.
        return make_verdict(context, Verdict::fails, "", "", std::string("the claim cannot be evaluated as stated: ") + e.what());
    } catch (const std::overflow_error& e) {
        return make_verdict(context, Verdict::fails, "", "", std::string("the claim cannot be evaluated as stated: ") + e.what());
    } catch (const std::exception& e) {
        throw EngineError("verifying claim " + claim.label + " (" + claim.location.str() + "): " + e.what());
    }
}

std::vector<ClaimVerdict> verify_claims(const Spec& spec, const Derivation& derivation, const Analysis& analysis, const ClaimsFile& claims,
                                        const VerifyOptions& options) {
    std::vector<ClaimVerdict> out;
    out.reserve(claims.claims.size());
    for (const auto& claim : claims.claims) out.push_back(verify_claim(spec, derivation, analysis, claim, options));
    return out;
}

}  // namespace secular
