#pragma once
// The beauty metrics, one per file (each opens with its formula); the table in
// metric_table.cpp lists them for `duorender compare`.
#include "common/metrics/metric.h"

namespace duo {

MetricResult mae(const MetricInput& in);        // mae.cpp
MetricResult mse(const MetricInput& in);        // mse.cpp
MetricResult rmse_metric(const MetricInput& in);// rmse.cpp
MetricResult max_error(const MetricInput& in);  // max_error.cpp
MetricResult psnr(const MetricInput& in);       // psnr.cpp
MetricResult relmse(const MetricInput& in);     // relmse.cpp
MetricResult smape(const MetricInput& in);      // smape.cpp
MetricResult ssim(const MetricInput& in);       // ssim.cpp

}  // namespace duo
