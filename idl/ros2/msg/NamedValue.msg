# One named secondary parameter of the dog model (ethoarena::sst::NamedValue).
string<=48 name
float64 value
