# The observer's classification of one step (ethoarena::sst::ObserverEvent, topic
# /ethoarena/sst/observer/event). behaviour: playing, door, circling, exploring or passive.
uint64 step
float64 time
int32 episode
string<=32 behaviour
bool contact_owner
bool contact_stranger
