"""Pictures, recordings and progress (extra ``[viz]``): stack drawings, world and
trajectory plots, rerun recordings, progress bars. Rendering never lives in the model.
"""
