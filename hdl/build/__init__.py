"""From components to files: Verilog/RTLIL/ROM images (:mod:`subsume.hdl.build.emit`) and YoWASP
synthesis reports and bitstreams (:mod:`subsume.hdl.build.synth`)."""
