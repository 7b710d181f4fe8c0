#pragma once
// Benchmarks run by `microsim-cli bench NAME [--json] [options]`. Each family
// (tissue, suture, collision, runtime, ...) lives in its own files and registers
// itself with a static BenchRegistration.
#include <QString>
#include <QStringList>

#include <vector>

namespace microsim::bench {

struct BenchArgs {
    QStringList args;  // options after the benchmark name (--json already removed)
    bool json = false;
};

struct Benchmark {
    const char* name;
    const char* summary;
    // Prints its report (one JSON document on stdout with --json) and returns the
    // exit code: non-zero when the benchmark itself failed (e.g. engines disagree).
    int (*run)(const BenchArgs& args);
};

const std::vector<Benchmark>& benchmarks();
const Benchmark* findBenchmark(const QString& name);

struct BenchRegistration {
    explicit BenchRegistration(Benchmark b);
};

}  // namespace microsim::bench
