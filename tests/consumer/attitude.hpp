#pragma once
// The example's interface: start the sensor once, then one estimate per sample period.

/// Probes, resets and configures the MPU-6050; false when it does not answer or verify.
bool attitude_start();
/// Reads one sample and updates the filter; the orientation (sensor to earth, w first) in
/// `wxyz`. False when the read failed (the estimate is then unchanged).
bool attitude_step(float (&wxyz)[4]);
