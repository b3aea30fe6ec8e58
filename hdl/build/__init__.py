"""From components to files: Verilog/RTLIL/ROM images (:mod:`hdl.build.emit`) and YoWASP
synthesis reports and bitstreams (:mod:`hdl.build.synth`)."""
