"""The host side of the hardware: the table-loader protocol and ``subsume load`` (pure Python + pyserial)."""
