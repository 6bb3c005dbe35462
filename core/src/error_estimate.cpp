#include "error_estimate.h"

#include <algorithm>

namespace radiant {

double ErrorTile::relmse_sum(uint64_t &count) const {
    // The variance of a pixel's mean over its squared mean, both from the same samples, is
    // biased low: a rare bright sample raises both together (the Cornell box at its list
    // settings reads 0.82x the true relMSE at 32 spp, 0.92x at 128). Each half's variance over
    // the other half's mean is free of that correlation; the other half's squared mean gets
    // three times its variance added, the second-order term of E[1 / x^2], so that what is
    // left errs high (1.19x at 32 spp, 1.02x at 128) and a target error is met, not missed.
    constexpr double c = 0.01;
    double sum = 0;
    for (size_t i = 0; i < m_sums.size(); i += Stride) {
        const double *e = &m_sums[i], *o = &m_sums[i + Half];
        const double ne = e[6], no = o[6], n = ne + no;
        if (ne < 2 || no < 2) continue;
        for (int k = 0; k < 3; ++k) {
            double me = e[k] / ne, mo = o[k] / no;
            double ve = std::max(e[3 + k] / ne - me * me, 0.0) * ne / (ne - 1);
            double vo = std::max(o[3 + k] / no - mo * mo, 0.0) * no / (no - 1);
            double de = (me + c) * (me + c) + 3 * ve / ne, dn = (mo + c) * (mo + c) + 3 * vo / no;
            sum += 0.5 * (ve / dn + vo / de) / n;
        }
        count += 3;
    }
    return sum;
}

} // namespace radiant
