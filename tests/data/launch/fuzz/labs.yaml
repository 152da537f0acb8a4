domain: 201
components:
  - {name: arena, binary: ethoarena-arena}
  - {name: dog_brain, binary: ethoarena-dog-brain}
  - {name: owner, binary: ethoarena-cyberdevice}
labs:
  arena: {address: 10.78.0.1, role: [arena, observer], components: [arena]}
  brain: {address: 10.78.0.2, interface: wan0, role: brain, components: [dog_brain]}
  devices: {address: 10.78.0.3, role: device, components: [owner]}
security: true
security_dir: pki
