"""The code generators of seamless: trained models and binding tables as plain C.

emit      the conventions every generated file shares (banner, ABI lock, exact literals,
          writing and the check for drift)
models    action models -> runtime/models/ (sr_model_<action>.{c,h}, sr_models.{c,h})
bindings  binding tables -> runtime/bindings/ (sr_bindings_<domain>.c, sr_bindings.{c,h})

The generators take the toolchain's objects (a trained model, a loaded binding table) and
import nothing of the toolchain, so that the C they emit depends on their input alone.
"""
