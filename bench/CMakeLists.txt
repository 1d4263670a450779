# Google Benchmark kernels
