"""Noise written once (:mod:`.model`), built from real calibration data (:mod:`.calibration`) or uniform
presets, routed to a device (:mod:`.routing`) and emitted to Aer, Cirq and Braket (:mod:`.to_sdks`)."""

from .calibration import fake_backends, noise_from_backend
from .model import (
           CHANNELS,
           Channel,
           GateNoise,
           NoiseError,
           NoiseModel,
           QubitNoise,
           relaxation,
           uniform_noise,
)
from .routing import RoutedCircuit, route
from .to_sdks import (
           SDKS,
           aer_noise_model,
           braket_noisy_circuit,
           cirq_noisy_circuit,
           exact_distribution,
)

__all__ = ["CHANNELS", "Channel", "GateNoise", "NoiseError", "NoiseModel", "QubitNoise", "RoutedCircuit", "SDKS",
           "aer_noise_model", "braket_noisy_circuit", "cirq_noisy_circuit", "exact_distribution", "fake_backends",
           "noise_from_backend", "relaxation", "route", "uniform_noise"]
