#include "bench_registry.h"

namespace microsim::bench {

namespace {
std::vector<Benchmark>& registry()
{
    static std::vector<Benchmark> r;
    return r;
}
}  // namespace

const std::vector<Benchmark>& benchmarks() { return registry(); }

const Benchmark* findBenchmark(const QString& name)
{
    for (const auto& b : registry())
        if (name == QLatin1String(b.name)) return &b;
    return nullptr;
}

BenchRegistration::BenchRegistration(Benchmark b) { registry().push_back(b); }

}  // namespace microsim::bench
