# Values that YAML 1.1 (rosparam's PyYAML) and YAML 1.2 type differently, or that people
# misread. params.test loads this file into the parameter server; test_params.cpp holds
# the offline reader (FlatYaml) to what the server then holds, value by value.
yes_word: yes
on_word: on
off_word: Off
true_capital: True
no_capitals: NO
y_letter: y
exponent_without_dot: 1e-3
exponent: 1.0e-3
unsigned_exponent: 1.5e3
leading_dot: .5
signed_leading_dot: -.5
trailing_dot: 5.
octal: 017
not_octal: 09
hex: 0x1F
binary: 0b101
underscores: 1_000
sexagesimal: 1:30
integer: 64
integral_float: 64.0
half: 64.5
quoted_number: '5'
quoted_boolean: "yes"
none_word: none
tagged_string: !!str on
tagged_float: !!float 2
infinity: .inf
calibration: 0.1:0.2 0.9:0.8
