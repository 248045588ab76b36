"""Errors of device submission; each is a QuantumError (a ValueError)."""

from ..errors import QuantumError


class DeviceError(QuantumError):
    """Unknown or malformed device name, a device that is offline, a circuit wider than the device."""


class CredentialsError(DeviceError):
    """No account for the vendor's service: the message says how to set one up."""


class ConfirmationRequired(DeviceError):
    """A submission to a real device without ``confirm=True``; the message is the dry run."""


class JobFailedError(DeviceError):
    """The vendor reports the job failed or was cancelled; the message carries its reason."""


class JobRecordError(DeviceError):
    """A job record that does not exist or cannot be read."""
