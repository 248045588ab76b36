"""Real quantum devices through the vendors' own clients: IBM Quantum (qiskit-ibm-runtime's SamplerV2,
local testing mode on fake backends) and Amazon Braket (AwsDevice, LocalSimulator), with a dry run,
an explicit confirmation, and job records that survive the process."""

from .braket import cost_usd, price, price_table
from .errors import (
           ConfirmationRequired,
           CredentialsError,
           DeviceError,
           JobFailedError,
           JobRecordError,
)
from .records import CircuitRecord, JobRecord, jobs_dir, list_records, load
from .submission import (
           SubmissionPlan,
           dry_run,
           fetch,
           is_device_backend,
           job_status,
           resolve,
           run_on_device,
           submit,
)

__all__ = ["CircuitRecord", "ConfirmationRequired", "cost_usd", "CredentialsError", "DeviceError", "JobFailedError", "JobRecord",
           "JobRecordError", "SubmissionPlan", "dry_run", "fetch", "is_device_backend", "job_status", "jobs_dir",
           "list_records", "load", "price", "price_table", "resolve", "run_on_device", "submit"]
