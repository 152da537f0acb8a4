# The FRI automaton's state vector, once per step (ethoarena::sst::DogState, topic
# /ethoarena/sst/dog/state). Values in [0, 1], in DogInfo.state_names order.
string<=32 id
uint64 tick
uint64 step
float64 time
float64[<=64] states
