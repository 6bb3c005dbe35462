// The switch behind the integrators' `NAME_nomis` test builds (RADIANT_TEST_DROP_NEE_MIS):
// next-event estimation without its MIS weight, a small error that the reference tests must
// catch. Each integrator tests `NeeMis` where it weights its emitter samples.
#pragma once

namespace radiant {

#ifdef RADIANT_TEST_DROP_NEE_MIS
constexpr bool NeeMis = false;
#else
constexpr bool NeeMis = true;
#endif

} // namespace radiant
