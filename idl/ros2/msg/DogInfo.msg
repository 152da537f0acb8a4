# What the dog brain runs: its profile (in [0, 1]) and the secondary parameters computed from it
# (ethoarena::sst::DogInfo, topic /ethoarena/sst/dog/info, latched).
string<=32 id
string<=64 profile_name
string<=256 profile_file
float64 anxiety
float64 acceptance
float64 attachment
NamedValue[<=32] secondary
string<=48[<=64] state_names
