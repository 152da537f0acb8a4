# An operator's command to one cyberdevice (ethoarena::sst::OperatorCommand, topic
# /ethoarena/sst/device/operator): a scenario statement without time and role, e.g.
# "walk_to 2.0,3.5", "sit owner_chair", "leave".
string<=32 id
uint64 seq
string<=128 command
