"""Models made and measured: training, evaluation and its metrics, the floors dev set, the
reproduction and its report, the benchmarks, attention analysis."""
