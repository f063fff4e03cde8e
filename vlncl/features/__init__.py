"""Features: pretrained CNN encoders of rendered views, the HDF5 feature store, and observation providers."""

from .encoders import Encoder, encoder_names, get_encoder_spec, register_encoder
from .store import FeatureStore, StoreWriter, merge_stores

__all__ = ["Encoder", "FeatureStore", "StoreWriter", "encoder_names", "get_encoder_spec", "merge_stores", "register_encoder"]
