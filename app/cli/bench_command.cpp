// `microsim-cli bench NAME [--json] [options]`: dispatches to the benchmark
// families in tests/bench.
#include "cli_command.h"

#ifdef MICROSIM_HAVE_BENCH
#include "bench_registry.h"
#endif

namespace microsim::cli {
namespace {

int runBench(const CliContext& ctx)
{
#ifdef MICROSIM_HAVE_BENCH
    QStringList args = ctx.args;
    const bool json = takeFlag(args, QStringLiteral("--json"));
    if (args.isEmpty() || args.first().startsWith(QLatin1String("--"))) {
        QString names;
        for (const auto& b : bench::benchmarks())
            names += QStringLiteral("  %1  %2\n").arg(QLatin1String(b.name), -10).arg(QLatin1String(b.summary));
        return usageError(QStringLiteral("usage: microsim-cli bench NAME [--json]\nbenchmarks:\n") + names);
    }
    const QString name = args.takeFirst();
    const bench::Benchmark* b = bench::findBenchmark(name);
    if (!b) return usageError(QStringLiteral("unknown benchmark '%1'").arg(name));
    return b->run(bench::BenchArgs{args, json});
#else
    Q_UNUSED(ctx);
    printErr(QStringLiteral("this build has no benchmarks (configured with MICROSIM_BUILD_BENCH=OFF)"));
    return 1;
#endif
}

const CliRegistration reg{{"bench", "run a benchmark (tissue, suture, collision, runtime, ...)", &runBench}};

}  // namespace
}  // namespace microsim::cli
