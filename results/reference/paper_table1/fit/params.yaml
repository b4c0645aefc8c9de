format: anisogran-model-parameters
format_version: 1
tool: fit
tool_version: 0.1.0
command_line: build/bin/fit --compression results/paper_table1/compress/w3/unloading.h5 --moduli results/paper_table1/path/w3/nu0.691.h5 results/paper_table1/path/w3/nu0.706.h5 results/paper_table1/path/w3/nu0.75.h5 results/paper_table1/path/w3/nu0.781.h5 results/paper_table1/path/w3/nu0.812.h5 --shear results/paper_table1/shear/w3/nu0.691/series.h5 results/paper_table1/shear/w3/nu0.706/series.h5 results/paper_table1/shear/w3/nu0.75/series.h5 results/paper_table1/shear/w3/nu0.781/series.h5 results/paper_table1/shear/w3/nu0.812/series.h5 --plateau-strain-from 0.2 --scene config/scenes/paper.yaml --out results/paper_table1/fit/params.yaml --out-h5 results/paper_table1/fit/params.h5 --table results/paper_table1/fit/table
created: 2026-12-24T03:27:42Z
parent_sha256:
  config/scenes/paper.yaml: d2274005782d74094d1fd92fc8e9964b61bba18487a542d63746b550bf25327a
  results/paper_table1/compress/w3/unloading.h5: da6c5773253e42a77360ba4efd4d4c12bc58f7892dcc4524510fe05132b04a5f
  results/paper_table1/path/w3/nu0.691.h5: fc2996b1174a2a821d197b374490c46255a27d0e0f597522fff6a7d8cdd82ef1
  results/paper_table1/path/w3/nu0.706.h5: 51d99c05d3a522f26e7ad8c8e32c464c22d328884c74912fbfc0dd00360be3a4
  results/paper_table1/path/w3/nu0.75.h5: 20bfa51dfca985eabc87ca99c20f8858c61698aae1df8c6cecb75caf3e081273
  results/paper_table1/path/w3/nu0.781.h5: 7cf21f62531b929ee379e78c2182e2e02273177c8952ca879f44d6cd783e6d29
  results/paper_table1/path/w3/nu0.812.h5: 955a8f1848ad9dd4e017cf2f71d6eb583c33de23f4e6ddcd669f10b29be822bd
  results/paper_table1/shear/w3/nu0.691/series.h5: 98a3c334cc6f4cb1c95354e6a04c040632550e4fad29122deeb31862bc83b403
  results/paper_table1/shear/w3/nu0.706/series.h5: b41917c85f0ac3973bfb74f7c6c0489323302968695e082de3314cc2db4dcaaf
  results/paper_table1/shear/w3/nu0.75/series.h5: e0673268ef75042b8c9ebfd69f07df2f01357e7bbf8e633966bd6d1893b08f64
  results/paper_table1/shear/w3/nu0.781/series.h5: 2d331a54ab1861a0c4be0f29358e0641c8695e5973519a982eed69017a96a1ff
  results/paper_table1/shear/w3/nu0.812/series.h5: ea98804dddadca461344ed478f0e27b4bea23ad28270b511a33f644578ded0d4
calibration: paper
model:
  compression:
    nu_c: 0.66467251172952813
    C0: 5.8540884047457089
    C1: 8.2013104257000027
    alpha: 0.54924890130600257
    phi_c: 0.14845124721088279
    phi_v: 17.127923459949834
    g3: 1.22
  bulk_modulus:
    p0: 0.040151052899350378
    gamma_p: 0.054006018651268056
    nu_c: 0.65800000000000003
    g3: 1.22
    pressure_exponent: 1
  a_I: 1.0251619163464103
  a_II: 1.1641242653997348
  shear_modulus:
    ratio_max: 0.50447005743324103
    fabric_min: 4.0017920588589417
    fabric_scale: 2.0282129147664043
    g_I: 117.7357568757547
  shear_evolution:
    - volume_fraction: 0.69099999999999984
      s_dev_max: 0.18917386458837782
      F_dev_max: 0.14493849099471476
      beta_F: 28.701409027587072
    - volume_fraction: 0.70599999999999996
      s_dev_max: 0.1595134310587274
      F_dev_max: 0.12391794828288646
      beta_F: 33.728999317541849
    - volume_fraction: 0.75000000000000044
      s_dev_max: 0.13100680368307324
      F_dev_max: 0.084037870197460465
      beta_F: 38.856317445035017
    - volume_fraction: 0.78099999999999969
      s_dev_max: 0.1152256498050712
      F_dev_max: 0.061747425412527361
      beta_F: 33.016255699356456
    - volume_fraction: 0.81200000000000006
      s_dev_max: 0.11929488028111497
      F_dev_max: 0.045576366097766136
      beta_F: 26.168971888308192
  s_dev_max_vs_nu:
    at_jamming: 0.20498564288989357
    decay: 2.7779699389959007
    nu_c: 0.65800000000000003
  F_dev_max_vs_nu:
    at_jamming: 0.19686425587020467
    decay: 6.1968863413899511
    nu_c: 0.65800000000000003
  beta_F_vs_nu:
    at_jamming: 33.829920465156405
    decay: 0.38737667718323288
    nu_c: 0.65800000000000003
calibrations:
  paper:
    model:
      compression:
        nu_c: 0.66467251172952813
        C0: 5.8540884047457089
        C1: 8.2013104257000027
        alpha: 0.54924890130600257
        phi_c: 0.14845124721088279
        phi_v: 17.127923459949834
        g3: 1.22
      bulk_modulus:
        p0: 0.040151052899350378
        gamma_p: 0.054006018651268056
        nu_c: 0.65800000000000003
        g3: 1.22
        pressure_exponent: 1
      a_I: 1.0251619163464103
      a_II: 1.1641242653997348
      shear_modulus:
        ratio_max: 0.50447005743324103
        fabric_min: 4.0017920588589417
        fabric_scale: 2.0282129147664043
        g_I: 117.7357568757547
      shear_evolution:
        - volume_fraction: 0.69099999999999984
          s_dev_max: 0.18917386458837782
          F_dev_max: 0.14493849099471476
          beta_F: 28.701409027587072
        - volume_fraction: 0.70599999999999996
          s_dev_max: 0.1595134310587274
          F_dev_max: 0.12391794828288646
          beta_F: 33.728999317541849
        - volume_fraction: 0.75000000000000044
          s_dev_max: 0.13100680368307324
          F_dev_max: 0.084037870197460465
          beta_F: 38.856317445035017
        - volume_fraction: 0.78099999999999969
          s_dev_max: 0.1152256498050712
          F_dev_max: 0.061747425412527361
          beta_F: 33.016255699356456
        - volume_fraction: 0.81200000000000006
          s_dev_max: 0.11929488028111497
          F_dev_max: 0.045576366097766136
          beta_F: 26.168971888308192
      s_dev_max_vs_nu:
        at_jamming: 0.20498564288989357
        decay: 2.7779699389959007
        nu_c: 0.65800000000000003
      F_dev_max_vs_nu:
        at_jamming: 0.19686425587020467
        decay: 6.1968863413899511
        nu_c: 0.65800000000000003
      beta_F_vs_nu:
        at_jamming: 33.829920465156405
        decay: 0.38737667718323288
        nu_c: 0.65800000000000003
    row_selections:
      - relation: compression branch
        source: results/paper_table1/compress/w3/unloading.h5
        used: 168
        dropped:
          "not jammed: P* <= 0, C* = 0 or phi_r = 1": 29
          "not in equilibrium: E_kin/E_el > 0.01": 11
    shear_curves:
      - volume_fraction: 0.69099999999999984
        series: 1
        s_dev:
          peak: 0.19178345251514645
          peak_strain: 0.08603263214544403
          plateau: 0.13628436306717226
          plateau_standard_error: 0.00074135717799081392
        F_dev:
          peak: 0.14051630933436443
          peak_strain: 0.083407828096311198
          plateau: 0.10151448043845322
          plateau_standard_error: 0.00051896358176450636
      - volume_fraction: 0.70599999999999996
        series: 1
        s_dev:
          peak: 0.17150053715553004
          peak_strain: 0.10066740991195613
          plateau: 0.13492521245137939
          plateau_standard_error: 0.00057392660234292022
        F_dev:
          peak: 0.12588009712837736
          peak_strain: 0.10329221396108897
          plateau: 0.10115261387371929
          plateau_standard_error: 0.00052565954855416373
      - volume_fraction: 0.75000000000000044
        series: 1
        s_dev:
          peak: 0.14261165732351594
          peak_strain: 0.10575835489158564
          plateau: 0.12235599118661539
          plateau_standard_error: 0.00061835572587057817
        F_dev:
          peak: 0.091961852608915332
          peak_strain: 0.14075574221335652
          plateau: 0.079738983158557597
          plateau_standard_error: 0.00040782924454481486
      - volume_fraction: 0.78099999999999969
        series: 1
        s_dev:
          peak: 0.12664495154924477
          peak_strain: 0.23178196203841345
          plateau: 0.11041955594680697
          plateau_standard_error: 0.00059864207267447509
        F_dev:
          peak: 0.07659386319794495
          peak_strain: 0.13728912692347836
          plateau: 0.058107614706687148
          plateau_standard_error: 0.00041292301750020326
      - volume_fraction: 0.81200000000000006
        series: 1
        s_dev:
          peak: 0.12527369557093787
          peak_strain: 0.32329585954024231
          plateau: 0.10638014314516975
          plateau_standard_error: 0.00065288529032138788
        F_dev:
          peak: 0.060588433005613333
          peak_strain: 0.21130435459995126
          plateau: 0.046164836827930218
          plateau_standard_error: 0.00043565690362654016
  ours:
    model:
      compression:
        nu_c: 0.66467251172970532
        C0: 5.8540884047883148
        C1: 8.2013104257322986
        alpha: 0.54924890131544712
        phi_c: 0.14845124721040651
        phi_v: 17.127923459966187
        g3: 1.2497332957025811
      bulk_modulus:
        p0: 0.04335344491924515
        gamma_p: 0.13999989051119507
        nu_c: 0.66467251172970532
        g3: 1.2497332957025811
        pressure_exponent: 1
      a_I: 1.0251619163464103
      a_II: 1.1641242653997348
      shear_modulus:
        ratio_max: 0.49835159533217677
        fabric_min: 4.1408915146023002
        fabric_scale: 1.8610590335656307
        g_I: 119.3440520079251
      shear_evolution:
        - volume_fraction: 0.69099999999999984
          s_dev_max: 0.18917386458837782
          F_dev_max: 0.14493849099471476
          beta_F: 28.701409027587072
        - volume_fraction: 0.70599999999999996
          s_dev_max: 0.1595134310587274
          F_dev_max: 0.12391794828288646
          beta_F: 33.728999317541849
        - volume_fraction: 0.75000000000000044
          s_dev_max: 0.13100680368307324
          F_dev_max: 0.084037870197460465
          beta_F: 38.856317445035017
        - volume_fraction: 0.78099999999999969
          s_dev_max: 0.1152256498050712
          F_dev_max: 0.061747425412527361
          beta_F: 33.016255699356456
        - volume_fraction: 0.81200000000000006
          s_dev_max: 0.11929488028111497
          F_dev_max: 0.045576366097766136
          beta_F: 26.168971888308192
      s_dev_max_vs_nu:
        at_jamming: 0.19929171841131968
        decay: 2.8061402077339084
        nu_c: 0.66467251172970532
      F_dev_max_vs_nu:
        at_jamming: 0.18487396414999563
        decay: 6.2597264584259902
        nu_c: 0.66467251172970532
      beta_F_vs_nu:
        at_jamming: 33.69728941391498
        decay: 0.39130490446699751
        nu_c: 0.66467251172970532
    row_selections:
      - relation: compression branch
        source: results/paper_table1/compress/w3/unloading.h5
        used: 168
        dropped:
          "not jammed: P* <= 0, C* = 0 or phi_r = 1": 29
          "not in equilibrium: E_kin/E_el > 0.01": 11
    shear_curves:
      - volume_fraction: 0.69099999999999984
        series: 1
        s_dev:
          peak: 0.19178345251514645
          peak_strain: 0.08603263214544403
          plateau: 0.13628436306717226
          plateau_standard_error: 0.00074135717799081392
        F_dev:
          peak: 0.14051630933436443
          peak_strain: 0.083407828096311198
          plateau: 0.10151448043845322
          plateau_standard_error: 0.00051896358176450636
      - volume_fraction: 0.70599999999999996
        series: 1
        s_dev:
          peak: 0.17150053715553004
          peak_strain: 0.10066740991195613
          plateau: 0.13492521245137939
          plateau_standard_error: 0.00057392660234292022
        F_dev:
          peak: 0.12588009712837736
          peak_strain: 0.10329221396108897
          plateau: 0.10115261387371929
          plateau_standard_error: 0.00052565954855416373
      - volume_fraction: 0.75000000000000044
        series: 1
        s_dev:
          peak: 0.14261165732351594
          peak_strain: 0.10575835489158564
          plateau: 0.12235599118661539
          plateau_standard_error: 0.00061835572587057817
        F_dev:
          peak: 0.091961852608915332
          peak_strain: 0.14075574221335652
          plateau: 0.079738983158557597
          plateau_standard_error: 0.00040782924454481486
      - volume_fraction: 0.78099999999999969
        series: 1
        s_dev:
          peak: 0.12664495154924477
          peak_strain: 0.23178196203841345
          plateau: 0.11041955594680697
          plateau_standard_error: 0.00059864207267447509
        F_dev:
          peak: 0.07659386319794495
          peak_strain: 0.13728912692347836
          plateau: 0.058107614706687148
          plateau_standard_error: 0.00041292301750020326
      - volume_fraction: 0.81200000000000006
        series: 1
        s_dev:
          peak: 0.12527369557093787
          peak_strain: 0.32329585954024231
          plateau: 0.10638014314516975
          plateau_standard_error: 0.00065288529032138788
        F_dev:
          peak: 0.060588433005613333
          peak_strain: 0.21130435459995126
          plateau: 0.046164836827930218
          plateau_standard_error: 0.00043565690362654016
  free:
    model:
      compression:
        nu_c: 0.66467251172970532
        C0: 5.8540884047883148
        C1: 8.2013104257322986
        alpha: 0.54924890131544712
        phi_c: 0.14845124721040651
        phi_v: 17.127923459966187
        g3: 1.2497332957025811
      bulk_modulus:
        p0: 0.044468433186721883
        gamma_p: 0.18258210953592491
        nu_c: 0.66799615531704859
        g3: 1.2497332957025811
        pressure_exponent: 1
      a_I: 0.9820343803881012
      a_II: 1.115484917322261
      shear_modulus:
        ratio_max: 0.47696745704175031
        fabric_min: 4.6861076282775471
        fabric_scale: 1.2720485290031329
        g_I: 118.67327628230728
      shear_evolution:
        - volume_fraction: 0.69099999999999984
          s_dev_max: 0.14921352434038582
          F_dev_max: 0.11101847909740876
          beta_F: 57.131661360302338
        - volume_fraction: 0.70599999999999996
          s_dev_max: 0.13913643551545041
          F_dev_max: 0.10373784139849584
          beta_F: 53.845665217489078
        - volume_fraction: 0.75000000000000044
          s_dev_max: 0.12328253302109907
          F_dev_max: 0.079904972978841179
          beta_F: 44.494932547226654
        - volume_fraction: 0.78099999999999969
          s_dev_max: 0.11145398620724377
          F_dev_max: 0.060662685536706895
          beta_F: 36.508520708184129
        - volume_fraction: 0.81200000000000006
          s_dev_max: 0.10696481631003055
          F_dev_max: 0.045576366097766136
          beta_F: 26.168971888308192
      s_dev_max_vs_nu:
        at_jamming: 0.15684086160801561
        decay: 1.8963993281118989
        nu_c: 0.66799615531704859
      F_dev_max_vs_nu:
        at_jamming: 0.13323098985797235
        decay: 4.6316842787375094
        nu_c: 0.66799615531704859
      beta_F_vs_nu:
        at_jamming: 66.645715538183751
        decay: 3.8000873902551104
        nu_c: 0.66799615531704859
    row_selections:
      - relation: compression branch
        source: results/paper_table1/compress/w3/unloading.h5
        used: 168
        dropped:
          "not jammed: P* <= 0, C* = 0 or phi_r = 1": 29
          "not in equilibrium: E_kin/E_el > 0.01": 11
fits:
  - calibration: paper
    name: compression_branch
    equation: P* = p0 F_v/(g3 nu_c) x (1 - gamma_p x) (integral of Eq. (B)); C* = C0 + C1 (nu/nu_c - 1)^alpha; phi_r = phi_c exp(-phi_v (nu/nu_c - 1))
    data: "results/paper_table1/compress/w3/unloading.h5 (branch: unloading), 168 rows used, 29 left out (not jammed: P* <= 0, C* = 0 or phi_r = 1), 11 left out (not in equilibrium: E_kin/E_el > 0.01)"
    condition_number: 1363.0407847979707
    iterations: 5
    parameters:
      p0:
        value: 0.04023706449444419
        standard_error: 2.9756338446093096e-05
        n_points: 504
        dof: 496
        r_squared: 0.99998891353053077
        reduced_chi2: 3.3655671123907642
        flag: ok
      gamma_p:
        value: -0.037285787339341306
        standard_error: 0.0044460304415168484
        n_points: 504
        dof: 496
        r_squared: 0.99998891353053077
        reduced_chi2: 3.3655671123907642
        flag: ok
      nu_c:
        value: 0.66467251172952813
        standard_error: 1.1529559329608917e-05
        n_points: 504
        dof: 496
        r_squared: 0.99998891353053077
        reduced_chi2: 3.3655671123907642
        flag: ok
      C0:
        value: 5.8540884047457089
        standard_error: 0.02095176973974543
        n_points: 504
        dof: 496
        r_squared: 0.99998891353053077
        reduced_chi2: 3.3655671123907642
        flag: ok
      C1:
        value: 8.2013104257000027
        standard_error: 0.034191102622126088
        n_points: 504
        dof: 496
        r_squared: 0.99998891353053077
        reduced_chi2: 3.3655671123907642
        flag: ok
      alpha:
        value: 0.54924890130600257
        standard_error: 0.005727430339102624
        n_points: 504
        dof: 496
        r_squared: 0.99998891353053077
        reduced_chi2: 3.3655671123907642
        flag: ok
      phi_c:
        value: 0.14845124721088279
        standard_error: 0.003812272788868211
        n_points: 504
        dof: 496
        r_squared: 0.99998891353053077
        reduced_chi2: 3.3655671123907642
        flag: ok
      phi_v:
        value: 17.127923459949834
        standard_error: 0.18830636117435537
        n_points: 504
        dof: 496
        r_squared: 0.99998891353053077
        reduced_chi2: 3.3655671123907642
        flag: ok
  - calibration: paper
    name: bulk_modulus
    equation: Eq. (B), nu_c = 0.658 (the paper's) and g3 = 1.22 held
    data: results/paper_table1/path/w3/nu0.691.h5, results/paper_table1/path/w3/nu0.706.h5, results/paper_table1/path/w3/nu0.75.h5, results/paper_table1/path/w3/nu0.781.h5, results/paper_table1/path/w3/nu0.812.h5 (40 rows)
    condition_number: 32.739925138847504
    iterations: 1
    parameters:
      p0:
        value: 0.040151052899350378
        standard_error: 0.00017538835922274593
        n_points: 40
        dof: 38
        r_squared: 0.99815103180433895
        reduced_chi2: 2.5137738005510314e-05
        flag: ok
      gamma_p:
        value: 0.054006018651268056
        standard_error: 0.015661196913748412
        n_points: 40
        dof: 38
        r_squared: 0.99815103180433895
        reduced_chi2: 2.5137738005510314e-05
        flag: ok
  - calibration: paper
    name: first_anisotropy_modulus
    equation: Eq. (A_1) with F_dev along the path, dev(F):H0/|H0|
    data: results/paper_table1/path/w3/nu0.691.h5, results/paper_table1/path/w3/nu0.706.h5, results/paper_table1/path/w3/nu0.75.h5, results/paper_table1/path/w3/nu0.781.h5, results/paper_table1/path/w3/nu0.812.h5 (40 rows)
    condition_number: 1
    iterations: 0
    parameters:
      a_I:
        value: 1.0251619163464103
        standard_error: 0.025606588112600224
        n_points: 40
        dof: 39
        r_squared: 0.92190220431186298
        reduced_chi2: 2.0461459625024841e-05
        flag: ok
  - calibration: paper
    name: second_anisotropy_modulus
    equation: Eq. (A_2) with F_dev along the path, dev(F):H0/|H0|
    data: results/paper_table1/path/w3/nu0.691.h5, results/paper_table1/path/w3/nu0.706.h5, results/paper_table1/path/w3/nu0.75.h5, results/paper_table1/path/w3/nu0.781.h5, results/paper_table1/path/w3/nu0.812.h5 (40 rows)
    condition_number: 1
    iterations: 0
    parameters:
      a_II:
        value: 1.1641242653997348
        standard_error: 0.025086199283809049
        n_points: 40
        dof: 39
        r_squared: 0.93478715631964537
        reduced_chi2: 1.9638255920034111e-05
        flag: ok
  - calibration: paper
    name: first_anisotropy_modulus_magnitude
    equation: Eq. (A_1) with F_dev = Fsgn sqrt(2 J2)
    data: results/paper_table1/path/w3/nu0.691.h5, results/paper_table1/path/w3/nu0.706.h5, results/paper_table1/path/w3/nu0.75.h5, results/paper_table1/path/w3/nu0.781.h5, results/paper_table1/path/w3/nu0.812.h5 (40 rows)
    condition_number: 1
    iterations: 0
    parameters:
      a_I:
        value: 0.9820343803881012
        standard_error: 0.031041245493467921
        n_points: 40
        dof: 39
        r_squared: 0.87669390110840639
        reduced_chi2: 3.2305940798440566e-05
        flag: ok
  - calibration: paper
    name: second_anisotropy_modulus_magnitude
    equation: Eq. (A_2) with F_dev = Fsgn sqrt(2 J2)
    data: results/paper_table1/path/w3/nu0.691.h5, results/paper_table1/path/w3/nu0.706.h5, results/paper_table1/path/w3/nu0.75.h5, results/paper_table1/path/w3/nu0.781.h5, results/paper_table1/path/w3/nu0.812.h5 (40 rows)
    condition_number: 1
    iterations: 0
    parameters:
      a_II:
        value: 1.115484917322261
        standard_error: 0.031971180481294888
        n_points: 40
        dof: 39
        r_squared: 0.88619753126045198
        reduced_chi2: 3.4270580445676606e-05
        flag: ok
  - calibration: paper
    name: octahedral_shear_modulus
    equation: Eq. (G) with (G/B)_ini from Eq. (iso_GB); F_v^min = 4.00179 held (the jamming fabric)
    data: results/paper_table1/path/w3/nu0.691.h5, results/paper_table1/path/w3/nu0.706.h5, results/paper_table1/path/w3/nu0.75.h5, results/paper_table1/path/w3/nu0.781.h5, results/paper_table1/path/w3/nu0.812.h5 (40 rows)
    condition_number: 40.467442089152783
    iterations: 5
    parameters:
      ratio_max:
        value: 0.50447005743324103
        standard_error: 0.012419643491344392
        n_points: 40
        dof: 37
        r_squared: 0.88678951133205219
        reduced_chi2: 0.00044108278085933751
        flag: ok
      fabric_scale:
        value: 2.0282129147664043
        standard_error: 0.1217934025563033
        n_points: 40
        dof: 37
        r_squared: 0.88678951133205219
        reduced_chi2: 0.00044108278085933751
        flag: ok
      g_I:
        value: 117.7357568757547
        standard_error: 19.88924237008553
        n_points: 40
        dof: 37
        r_squared: 0.88678951133205219
        reduced_chi2: 0.00044108278085933751
        flag: ok
  - calibration: paper
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1/shear/w3/nu0.691/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.69099999999999984
    condition_number: 33.176957060390485
    iterations: 3
    parameters:
      s_dev_max:
        value: 0.18917386458837782
        standard_error: 0.0021513722665315997
        n_points: 115
        dof: 112
        r_squared: 0.97811205633850762
        reduced_chi2: 5.4923825144995411e-05
        flag: ok
      s_dev_initial:
        value: 0.0050817962658498139
        standard_error: 0.0026844113206298658
        n_points: 115
        dof: 112
        r_squared: 0.97811205633850762
        reduced_chi2: 5.4923825144995411e-05
        flag: ok
      beta_s:
        value: 33.848885822077449
        standard_error: 1.3789864169905028
        n_points: 115
        dof: 112
        r_squared: 0.97811205633850762
        reduced_chi2: 5.4923825144995411e-05
        flag: ok
  - calibration: paper
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1/shear/w3/nu0.691/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.69099999999999984
    condition_number: 48.94008334837357
    iterations: 4
    parameters:
      F_dev_max:
        value: 0.14493849099471476
        standard_error: 0.0018981596522703469
        n_points: 115
        dof: 112
        r_squared: 0.98420072441943907
        reduced_chi2: 2.6087246776713338e-05
        flag: ok
      F_dev_initial:
        value: -0.0060329114100293093
        standard_error: 0.0017791675992573674
        n_points: 115
        dof: 112
        r_squared: 0.98420072441943907
        reduced_chi2: 2.6087246776713338e-05
        flag: ok
      beta_F:
        value: 28.701409027587072
        standard_error: 1.101653129755005
        n_points: 115
        dof: 112
        r_squared: 0.98420072441943907
        reduced_chi2: 2.6087246776713338e-05
        flag: ok
  - calibration: paper
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1/shear/w3/nu0.706/series.h5, 116 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.70599999999999996
    condition_number: 21.057141626178488
    iterations: 6
    parameters:
      s_dev_max:
        value: 0.1595134310587274
        standard_error: 0.0011170635820190672
        n_points: 116
        dof: 113
        r_squared: 0.98710657283438419
        reduced_chi2: 2.5571515516121568e-05
        flag: ok
      s_dev_initial:
        value: -0.0048240932639914925
        standard_error: 0.0018894330558544342
        n_points: 116
        dof: 113
        r_squared: 0.98710657283438419
        reduced_chi2: 2.5571515516121568e-05
        flag: ok
      beta_s:
        value: 41.262083437827648
        standard_error: 1.1449128365948789
        n_points: 116
        dof: 113
        r_squared: 0.98710657283438419
        reduced_chi2: 2.5571515516121568e-05
        flag: ok
  - calibration: paper
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1/shear/w3/nu0.706/series.h5, 116 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.70599999999999996
    condition_number: 32.386728908966148
    iterations: 6
    parameters:
      F_dev_max:
        value: 0.12391794828288646
        standard_error: 0.0013757374468336212
        n_points: 116
        dof: 113
        r_squared: 0.98195873832242686
        reduced_chi2: 2.2944083860340864e-05
        flag: ok
      F_dev_initial:
        value: -0.0064776046269437101
        standard_error: 0.0017001058444646808
        n_points: 116
        dof: 113
        r_squared: 0.98195873832242686
        reduced_chi2: 2.2944083860340864e-05
        flag: ok
      beta_F:
        value: 33.728999317541849
        standard_error: 1.237242180974367
        n_points: 116
        dof: 113
        r_squared: 0.98195873832242686
        reduced_chi2: 2.2944083860340864e-05
        flag: ok
  - calibration: paper
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1/shear/w3/nu0.75/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.75000000000000044
    condition_number: 24.076512048953639
    iterations: 6
    parameters:
      s_dev_max:
        value: 0.13100680368307324
        standard_error: 0.0013406670714334972
        n_points: 115
        dof: 112
        r_squared: 0.97623736674921546
        reduced_chi2: 3.3017761078734641e-05
        flag: ok
      s_dev_initial:
        value: -0.0088915842496350289
        standard_error: 0.0022585289478203804
        n_points: 115
        dof: 112
        r_squared: 0.97623736674921546
        reduced_chi2: 3.3017761078734641e-05
        flag: ok
      beta_s:
        value: 39.830011526562899
        standard_error: 1.541366875538972
        n_points: 115
        dof: 112
        r_squared: 0.97623736674921546
        reduced_chi2: 3.3017761078734641e-05
        flag: ok
  - calibration: paper
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1/shear/w3/nu0.75/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.75000000000000044
    condition_number: 25.313389089619523
    iterations: 5
    parameters:
      F_dev_max:
        value: 0.084037870197460465
        standard_error: 0.0010913514130512991
        n_points: 115
        dof: 112
        r_squared: 0.97521059368675855
        reduced_chi2: 2.0564332099604989e-05
        flag: ok
      F_dev_initial:
        value: -0.023798195322345561
        standard_error: 0.0017694426957713737
        n_points: 115
        dof: 112
        r_squared: 0.97521059368675855
        reduced_chi2: 2.0564332099604989e-05
        flag: ok
      beta_F:
        value: 38.856317445035017
        standard_error: 1.5564184746968523
        n_points: 115
        dof: 112
        r_squared: 0.97521059368675855
        reduced_chi2: 2.0564332099604989e-05
        flag: ok
  - calibration: paper
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1/shear/w3/nu0.781/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.78099999999999969
    condition_number: 22.332850709085548
    iterations: 4
    parameters:
      s_dev_max:
        value: 0.1152256498050712
        standard_error: 0.0011200274075016654
        n_points: 115
        dof: 112
        r_squared: 0.97522795630398584
        reduced_chi2: 2.5353853270066758e-05
        flag: ok
      s_dev_initial:
        value: -0.005353749296593528
        standard_error: 0.0020081077419237896
        n_points: 115
        dof: 112
        r_squared: 0.97522795630398584
        reduced_chi2: 2.5353853270066758e-05
        flag: ok
      beta_s:
        value: 41.422660539397462
        standard_error: 1.605515238357152
        n_points: 115
        dof: 112
        r_squared: 0.97522795630398584
        reduced_chi2: 2.5353853270066758e-05
        flag: ok
  - calibration: paper
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1/shear/w3/nu0.781/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.78099999999999969
    condition_number: 36.059964167311648
    iterations: 5
    parameters:
      F_dev_max:
        value: 0.061747425412527361
        standard_error: 0.0011419623196179027
        n_points: 115
        dof: 112
        r_squared: 0.97186858705571821
        reduced_chi2: 1.4473102355048323e-05
        flag: ok
      F_dev_initial:
        value: -0.022658530633682884
        standard_error: 0.0014219410215301294
        n_points: 115
        dof: 112
        r_squared: 0.97186858705571821
        reduced_chi2: 1.4473102355048323e-05
        flag: ok
      beta_F:
        value: 33.016255699356456
        standard_error: 1.5486752643226112
        n_points: 115
        dof: 112
        r_squared: 0.97186858705571821
        reduced_chi2: 1.4473102355048323e-05
        flag: ok
  - calibration: paper
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1/shear/w3/nu0.812/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.81200000000000006
    condition_number: 60.427007723342342
    iterations: 5
    parameters:
      s_dev_max:
        value: 0.11929488028111497
        standard_error: 0.0020886888352297582
        n_points: 115
        dof: 112
        r_squared: 0.97714363916219693
        reduced_chi2: 2.4258919714430594e-05
        flag: ok
      s_dev_initial:
        value: -0.0028601712622440905
        standard_error: 0.0017025574088618245
        n_points: 115
        dof: 112
        r_squared: 0.97714363916219693
        reduced_chi2: 2.4258919714430594e-05
        flag: ok
      beta_s:
        value: 26.423353455737214
        standard_error: 1.2970681570616822
        n_points: 115
        dof: 112
        r_squared: 0.97714363916219693
        reduced_chi2: 2.4258919714430594e-05
        flag: ok
  - calibration: paper
    name: deviatoric_fabric_evolution
    equation: "F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the whole series: the rise did not bend, see notes)"
    data: "results/paper_table1/shear/w3/nu0.812/series.h5, 402 of 402 rows (the whole series: the rise did not bend, see notes)"
    volume_fraction: 0.81200000000000006
    condition_number: 8.6602409001193248
    iterations: 6
    parameters:
      F_dev_max:
        value: 0.045576366097766136
        standard_error: 0.00043377450709333005
        n_points: 402
        dof: 399
        r_squared: 0.85263450442980504
        reduced_chi2: 4.2819073669338036e-05
        flag: ok
      F_dev_initial:
        value: -0.028809107241988742
        standard_error: 0.0019374304170011306
        n_points: 402
        dof: 399
        r_squared: 0.85263450442980504
        reduced_chi2: 4.2819073669338036e-05
        flag: ok
      beta_F:
        value: 26.168971888308192
        standard_error: 1.1342505411286097
        n_points: 402
        dof: 399
        r_squared: 0.85263450442980504
        reduced_chi2: 4.2819073669338036e-05
        flag: ok
  - calibration: paper
    name: s_dev_max_vs_volume_fraction
    equation: q = q_c exp(-b (nu/nu_c - 1))
    data: per-series fits above, nu_c = 0.658
    condition_number: 14.116175859660492
    iterations: 6
    parameters:
      s_dev_max_at_jamming:
        value: 0.20498564288989357
        standard_error: 0.015381432800483152
        n_points: 5
        dof: 3
        r_squared: 0.88659647194484914
        reduced_chi2: 0.00014673584157890983
        flag: ok
      s_dev_max_decay:
        value: 2.7779699389959007
        standard_error: 0.58191064922951385
        n_points: 5
        dof: 3
        r_squared: 0.88659647194484914
        reduced_chi2: 0.00014673584157890983
        flag: ok
  - calibration: paper
    name: F_dev_max_vs_volume_fraction
    equation: q = q_c exp(-b (nu/nu_c - 1))
    data: per-series fits above, nu_c = 0.658
    condition_number: 13.37863759484239
    iterations: 4
    parameters:
      F_dev_max_at_jamming:
        value: 0.19686425587020467
        standard_error: 0.0020658671831837666
        n_points: 5
        dof: 3
        r_squared: 0.99939371774075014
        reduced_chi2: 1.4055638259051192e-06
        flag: ok
      F_dev_max_decay:
        value: 6.1968863413899511
        standard_error: 0.10218560734703128
        n_points: 5
        dof: 3
        r_squared: 0.99939371774075014
        reduced_chi2: 1.4055638259051192e-06
        flag: ok
  - calibration: paper
    name: beta_F_vs_volume_fraction
    equation: q = q_c exp(-b (nu/nu_c - 1))
    data: per-series fits above, nu_c = 0.658
    condition_number: 17.086021346791526
    iterations: 6
    parameters:
      beta_F_at_jamming:
        value: 33.829920465156405
        standard_error: 5.7055482815798433
        n_points: 5
        dof: 3
        r_squared: 0.04144533552114793
        reduced_chi2: 30.631683551365885
        flag: ok
      beta_F_decay:
        value: 0.38737667718323288
        standard_error: 1.1266809665537909
        n_points: 5
        dof: 3
        r_squared: 0.04144533552114793
        reduced_chi2: 30.631683551365885
        flag: ok
  - calibration: ours
    name: isotropic_fabric_scale
    equation: Eq. (Fveqn)
    data: "results/paper_table1/compress/w3/unloading.h5 (branch: unloading), 168 rows used, 29 left out (not jammed: P* <= 0, C* = 0 or phi_r = 1), 11 left out (not in equilibrium: E_kin/E_el > 0.01)"
    condition_number: 1
    iterations: 0
    parameters:
      g3:
        value: 1.2497332957025811
        standard_error: 0.00076357203652570381
        n_points: 168
        dof: 167
        r_squared: 0.99793240937166372
        reduced_chi2: 0.0036536017731130534
        flag: ok
  - calibration: ours
    name: compression_branch
    equation: P* = p0 F_v/(g3 nu_c) x (1 - gamma_p x) (integral of Eq. (B)); C* = C0 + C1 (nu/nu_c - 1)^alpha; phi_r = phi_c exp(-phi_v (nu/nu_c - 1))
    data: "results/paper_table1/compress/w3/unloading.h5 (branch: unloading), 168 rows used, 29 left out (not jammed: P* <= 0, C* = 0 or phi_r = 1), 11 left out (not in equilibrium: E_kin/E_el > 0.01)"
    condition_number: 1363.040783420859
    iterations: 5
    parameters:
      p0:
        value: 0.041217704279303172
        standard_error: 3.0481546762688783e-05
        n_points: 504
        dof: 496
        r_squared: 0.99998891353052843
        reduced_chi2: 3.3655671121630735
        flag: ok
      gamma_p:
        value: -0.037285787249229541
        standard_error: 0.0044460304581225444
        n_points: 504
        dof: 496
        r_squared: 0.99998891353052843
        reduced_chi2: 3.3655671121630735
        flag: ok
      nu_c:
        value: 0.66467251172970532
        standard_error: 1.1529559342782773e-05
        n_points: 504
        dof: 496
        r_squared: 0.99998891353052843
        reduced_chi2: 3.3655671121630735
        flag: ok
      C0:
        value: 5.8540884047883148
        standard_error: 0.020951769733186982
        n_points: 504
        dof: 496
        r_squared: 0.99998891353052843
        reduced_chi2: 3.3655671121630735
        flag: ok
      C1:
        value: 8.2013104257322986
        standard_error: 0.034191102623266793
        n_points: 504
        dof: 496
        r_squared: 0.99998891353052843
        reduced_chi2: 3.3655671121630735
        flag: ok
      alpha:
        value: 0.54924890131544712
        standard_error: 0.0057274303378400662
        n_points: 504
        dof: 496
        r_squared: 0.99998891353052843
        reduced_chi2: 3.3655671121630735
        flag: ok
      phi_c:
        value: 0.14845124721040651
        standard_error: 0.0038122727886608304
        n_points: 504
        dof: 496
        r_squared: 0.99998891353052843
        reduced_chi2: 3.3655671121630735
        flag: ok
      phi_v:
        value: 17.127923459966187
        standard_error: 0.18830636116511862
        n_points: 504
        dof: 496
        r_squared: 0.99998891353052843
        reduced_chi2: 3.3655671121630735
        flag: ok
  - calibration: ours
    name: bulk_modulus
    equation: Eq. (B), nu_c = 0.664673 (the compression branch's) and g3 = 1.24973 held
    data: results/paper_table1/path/w3/nu0.691.h5, results/paper_table1/path/w3/nu0.706.h5, results/paper_table1/path/w3/nu0.75.h5, results/paper_table1/path/w3/nu0.781.h5, results/paper_table1/path/w3/nu0.812.h5 (40 rows)
    condition_number: 28.269437225163205
    iterations: 1
    parameters:
      p0:
        value: 0.04335344491924515
        standard_error: 0.00015829332426788999
        n_points: 40
        dof: 38
        r_squared: 0.99851780305819982
        reduced_chi2: 2.0151281391955687e-05
        flag: ok
      gamma_p:
        value: 0.13999989051119507
        standard_error: 0.013463253624904057
        n_points: 40
        dof: 38
        r_squared: 0.99851780305819982
        reduced_chi2: 2.0151281391955687e-05
        flag: ok
  - calibration: ours
    name: first_anisotropy_modulus
    equation: Eq. (A_1) with F_dev along the path, dev(F):H0/|H0|
    data: results/paper_table1/path/w3/nu0.691.h5, results/paper_table1/path/w3/nu0.706.h5, results/paper_table1/path/w3/nu0.75.h5, results/paper_table1/path/w3/nu0.781.h5, results/paper_table1/path/w3/nu0.812.h5 (40 rows)
    condition_number: 1
    iterations: 0
    parameters:
      a_I:
        value: 1.0251619163464103
        standard_error: 0.025606588112600224
        n_points: 40
        dof: 39
        r_squared: 0.92190220431186298
        reduced_chi2: 2.0461459625024841e-05
        flag: ok
  - calibration: ours
    name: second_anisotropy_modulus
    equation: Eq. (A_2) with F_dev along the path, dev(F):H0/|H0|
    data: results/paper_table1/path/w3/nu0.691.h5, results/paper_table1/path/w3/nu0.706.h5, results/paper_table1/path/w3/nu0.75.h5, results/paper_table1/path/w3/nu0.781.h5, results/paper_table1/path/w3/nu0.812.h5 (40 rows)
    condition_number: 1
    iterations: 0
    parameters:
      a_II:
        value: 1.1641242653997348
        standard_error: 0.025086199283809049
        n_points: 40
        dof: 39
        r_squared: 0.93478715631964537
        reduced_chi2: 1.9638255920034111e-05
        flag: ok
  - calibration: ours
    name: first_anisotropy_modulus_magnitude
    equation: Eq. (A_1) with F_dev = Fsgn sqrt(2 J2)
    data: results/paper_table1/path/w3/nu0.691.h5, results/paper_table1/path/w3/nu0.706.h5, results/paper_table1/path/w3/nu0.75.h5, results/paper_table1/path/w3/nu0.781.h5, results/paper_table1/path/w3/nu0.812.h5 (40 rows)
    condition_number: 1
    iterations: 0
    parameters:
      a_I:
        value: 0.9820343803881012
        standard_error: 0.031041245493467921
        n_points: 40
        dof: 39
        r_squared: 0.87669390110840639
        reduced_chi2: 3.2305940798440566e-05
        flag: ok
  - calibration: ours
    name: second_anisotropy_modulus_magnitude
    equation: Eq. (A_2) with F_dev = Fsgn sqrt(2 J2)
    data: results/paper_table1/path/w3/nu0.691.h5, results/paper_table1/path/w3/nu0.706.h5, results/paper_table1/path/w3/nu0.75.h5, results/paper_table1/path/w3/nu0.781.h5, results/paper_table1/path/w3/nu0.812.h5 (40 rows)
    condition_number: 1
    iterations: 0
    parameters:
      a_II:
        value: 1.115484917322261
        standard_error: 0.031971180481294888
        n_points: 40
        dof: 39
        r_squared: 0.88619753126045198
        reduced_chi2: 3.4270580445676606e-05
        flag: ok
  - calibration: ours
    name: octahedral_shear_modulus
    equation: Eq. (G) with (G/B)_ini from Eq. (iso_GB); F_v^min = 4.14089 held (the jamming fabric)
    data: results/paper_table1/path/w3/nu0.691.h5, results/paper_table1/path/w3/nu0.706.h5, results/paper_table1/path/w3/nu0.75.h5, results/paper_table1/path/w3/nu0.781.h5, results/paper_table1/path/w3/nu0.812.h5 (40 rows)
    condition_number: 34.804379995996712
    iterations: 4
    parameters:
      ratio_max:
        value: 0.49835159533217677
        standard_error: 0.011336210497940976
        n_points: 40
        dof: 37
        r_squared: 0.89018502919090037
        reduced_chi2: 0.00042785340187457605
        flag: ok
      fabric_scale:
        value: 1.8610590335656307
        standard_error: 0.105729283195938
        n_points: 40
        dof: 37
        r_squared: 0.89018502919090037
        reduced_chi2: 0.00042785340187457605
        flag: ok
      g_I:
        value: 119.3440520079251
        standard_error: 19.60883752946425
        n_points: 40
        dof: 37
        r_squared: 0.89018502919090037
        reduced_chi2: 0.00042785340187457605
        flag: ok
  - calibration: ours
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1/shear/w3/nu0.691/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.69099999999999984
    condition_number: 33.176957060390485
    iterations: 3
    parameters:
      s_dev_max:
        value: 0.18917386458837782
        standard_error: 0.0021513722665315997
        n_points: 115
        dof: 112
        r_squared: 0.97811205633850762
        reduced_chi2: 5.4923825144995411e-05
        flag: ok
      s_dev_initial:
        value: 0.0050817962658498139
        standard_error: 0.0026844113206298658
        n_points: 115
        dof: 112
        r_squared: 0.97811205633850762
        reduced_chi2: 5.4923825144995411e-05
        flag: ok
      beta_s:
        value: 33.848885822077449
        standard_error: 1.3789864169905028
        n_points: 115
        dof: 112
        r_squared: 0.97811205633850762
        reduced_chi2: 5.4923825144995411e-05
        flag: ok
  - calibration: ours
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1/shear/w3/nu0.691/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.69099999999999984
    condition_number: 48.94008334837357
    iterations: 4
    parameters:
      F_dev_max:
        value: 0.14493849099471476
        standard_error: 0.0018981596522703469
        n_points: 115
        dof: 112
        r_squared: 0.98420072441943907
        reduced_chi2: 2.6087246776713338e-05
        flag: ok
      F_dev_initial:
        value: -0.0060329114100293093
        standard_error: 0.0017791675992573674
        n_points: 115
        dof: 112
        r_squared: 0.98420072441943907
        reduced_chi2: 2.6087246776713338e-05
        flag: ok
      beta_F:
        value: 28.701409027587072
        standard_error: 1.101653129755005
        n_points: 115
        dof: 112
        r_squared: 0.98420072441943907
        reduced_chi2: 2.6087246776713338e-05
        flag: ok
  - calibration: ours
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1/shear/w3/nu0.706/series.h5, 116 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.70599999999999996
    condition_number: 21.057141626178488
    iterations: 6
    parameters:
      s_dev_max:
        value: 0.1595134310587274
        standard_error: 0.0011170635820190672
        n_points: 116
        dof: 113
        r_squared: 0.98710657283438419
        reduced_chi2: 2.5571515516121568e-05
        flag: ok
      s_dev_initial:
        value: -0.0048240932639914925
        standard_error: 0.0018894330558544342
        n_points: 116
        dof: 113
        r_squared: 0.98710657283438419
        reduced_chi2: 2.5571515516121568e-05
        flag: ok
      beta_s:
        value: 41.262083437827648
        standard_error: 1.1449128365948789
        n_points: 116
        dof: 113
        r_squared: 0.98710657283438419
        reduced_chi2: 2.5571515516121568e-05
        flag: ok
  - calibration: ours
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1/shear/w3/nu0.706/series.h5, 116 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.70599999999999996
    condition_number: 32.386728908966148
    iterations: 6
    parameters:
      F_dev_max:
        value: 0.12391794828288646
        standard_error: 0.0013757374468336212
        n_points: 116
        dof: 113
        r_squared: 0.98195873832242686
        reduced_chi2: 2.2944083860340864e-05
        flag: ok
      F_dev_initial:
        value: -0.0064776046269437101
        standard_error: 0.0017001058444646808
        n_points: 116
        dof: 113
        r_squared: 0.98195873832242686
        reduced_chi2: 2.2944083860340864e-05
        flag: ok
      beta_F:
        value: 33.728999317541849
        standard_error: 1.237242180974367
        n_points: 116
        dof: 113
        r_squared: 0.98195873832242686
        reduced_chi2: 2.2944083860340864e-05
        flag: ok
  - calibration: ours
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1/shear/w3/nu0.75/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.75000000000000044
    condition_number: 24.076512048953639
    iterations: 6
    parameters:
      s_dev_max:
        value: 0.13100680368307324
        standard_error: 0.0013406670714334972
        n_points: 115
        dof: 112
        r_squared: 0.97623736674921546
        reduced_chi2: 3.3017761078734641e-05
        flag: ok
      s_dev_initial:
        value: -0.0088915842496350289
        standard_error: 0.0022585289478203804
        n_points: 115
        dof: 112
        r_squared: 0.97623736674921546
        reduced_chi2: 3.3017761078734641e-05
        flag: ok
      beta_s:
        value: 39.830011526562899
        standard_error: 1.541366875538972
        n_points: 115
        dof: 112
        r_squared: 0.97623736674921546
        reduced_chi2: 3.3017761078734641e-05
        flag: ok
  - calibration: ours
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1/shear/w3/nu0.75/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.75000000000000044
    condition_number: 25.313389089619523
    iterations: 5
    parameters:
      F_dev_max:
        value: 0.084037870197460465
        standard_error: 0.0010913514130512991
        n_points: 115
        dof: 112
        r_squared: 0.97521059368675855
        reduced_chi2: 2.0564332099604989e-05
        flag: ok
      F_dev_initial:
        value: -0.023798195322345561
        standard_error: 0.0017694426957713737
        n_points: 115
        dof: 112
        r_squared: 0.97521059368675855
        reduced_chi2: 2.0564332099604989e-05
        flag: ok
      beta_F:
        value: 38.856317445035017
        standard_error: 1.5564184746968523
        n_points: 115
        dof: 112
        r_squared: 0.97521059368675855
        reduced_chi2: 2.0564332099604989e-05
        flag: ok
  - calibration: ours
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1/shear/w3/nu0.781/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.78099999999999969
    condition_number: 22.332850709085548
    iterations: 4
    parameters:
      s_dev_max:
        value: 0.1152256498050712
        standard_error: 0.0011200274075016654
        n_points: 115
        dof: 112
        r_squared: 0.97522795630398584
        reduced_chi2: 2.5353853270066758e-05
        flag: ok
      s_dev_initial:
        value: -0.005353749296593528
        standard_error: 0.0020081077419237896
        n_points: 115
        dof: 112
        r_squared: 0.97522795630398584
        reduced_chi2: 2.5353853270066758e-05
        flag: ok
      beta_s:
        value: 41.422660539397462
        standard_error: 1.605515238357152
        n_points: 115
        dof: 112
        r_squared: 0.97522795630398584
        reduced_chi2: 2.5353853270066758e-05
        flag: ok
  - calibration: ours
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1/shear/w3/nu0.781/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.78099999999999969
    condition_number: 36.059964167311648
    iterations: 5
    parameters:
      F_dev_max:
        value: 0.061747425412527361
        standard_error: 0.0011419623196179027
        n_points: 115
        dof: 112
        r_squared: 0.97186858705571821
        reduced_chi2: 1.4473102355048323e-05
        flag: ok
      F_dev_initial:
        value: -0.022658530633682884
        standard_error: 0.0014219410215301294
        n_points: 115
        dof: 112
        r_squared: 0.97186858705571821
        reduced_chi2: 1.4473102355048323e-05
        flag: ok
      beta_F:
        value: 33.016255699356456
        standard_error: 1.5486752643226112
        n_points: 115
        dof: 112
        r_squared: 0.97186858705571821
        reduced_chi2: 1.4473102355048323e-05
        flag: ok
  - calibration: ours
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev) (the rise, eps_dev <= 0.1)
    data: results/paper_table1/shear/w3/nu0.812/series.h5, 115 of 402 rows (the rise, eps_dev <= 0.1)
    volume_fraction: 0.81200000000000006
    condition_number: 60.427007723342342
    iterations: 5
    parameters:
      s_dev_max:
        value: 0.11929488028111497
        standard_error: 0.0020886888352297582
        n_points: 115
        dof: 112
        r_squared: 0.97714363916219693
        reduced_chi2: 2.4258919714430594e-05
        flag: ok
      s_dev_initial:
        value: -0.0028601712622440905
        standard_error: 0.0017025574088618245
        n_points: 115
        dof: 112
        r_squared: 0.97714363916219693
        reduced_chi2: 2.4258919714430594e-05
        flag: ok
      beta_s:
        value: 26.423353455737214
        standard_error: 1.2970681570616822
        n_points: 115
        dof: 112
        r_squared: 0.97714363916219693
        reduced_chi2: 2.4258919714430594e-05
        flag: ok
  - calibration: ours
    name: deviatoric_fabric_evolution
    equation: "F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev) (the whole series: the rise did not bend, see notes)"
    data: "results/paper_table1/shear/w3/nu0.812/series.h5, 402 of 402 rows (the whole series: the rise did not bend, see notes)"
    volume_fraction: 0.81200000000000006
    condition_number: 8.6602409001193248
    iterations: 6
    parameters:
      F_dev_max:
        value: 0.045576366097766136
        standard_error: 0.00043377450709333005
        n_points: 402
        dof: 399
        r_squared: 0.85263450442980504
        reduced_chi2: 4.2819073669338036e-05
        flag: ok
      F_dev_initial:
        value: -0.028809107241988742
        standard_error: 0.0019374304170011306
        n_points: 402
        dof: 399
        r_squared: 0.85263450442980504
        reduced_chi2: 4.2819073669338036e-05
        flag: ok
      beta_F:
        value: 26.168971888308192
        standard_error: 1.1342505411286097
        n_points: 402
        dof: 399
        r_squared: 0.85263450442980504
        reduced_chi2: 4.2819073669338036e-05
        flag: ok
  - calibration: ours
    name: s_dev_max_vs_volume_fraction
    equation: q = q_c exp(-b (nu/nu_c - 1))
    data: per-series fits above, nu_c = 0.664673
    condition_number: 11.9946871357758
    iterations: 6
    parameters:
      s_dev_max_at_jamming:
        value: 0.19929171841131968
        standard_error: 0.013946028867304266
        n_points: 5
        dof: 3
        r_squared: 0.8865964719448497
        reduced_chi2: 0.00014673584157890912
        flag: ok
      s_dev_max_decay:
        value: 2.8061402077339084
        standard_error: 0.5878115696476125
        n_points: 5
        dof: 3
        r_squared: 0.8865964719448497
        reduced_chi2: 0.00014673584157890912
        flag: ok
  - calibration: ours
    name: F_dev_max_vs_volume_fraction
    equation: q = q_c exp(-b (nu/nu_c - 1))
    data: per-series fits above, nu_c = 0.664673
    condition_number: 10.884792541824758
    iterations: 4
    parameters:
      F_dev_max_at_jamming:
        value: 0.18487396414999563
        standard_error: 0.0017777922767810083
        n_points: 5
        dof: 3
        r_squared: 0.99939371774075014
        reduced_chi2: 1.4055638259050785e-06
        flag: ok
      F_dev_max_decay:
        value: 6.2597264584259902
        standard_error: 0.10322183022920091
        n_points: 5
        dof: 3
        r_squared: 0.99939371774075014
        reduced_chi2: 1.4055638259050785e-06
        flag: ok
  - calibration: ours
    name: beta_F_vs_volume_fraction
    equation: q = q_c exp(-b (nu/nu_c - 1))
    data: per-series fits above, nu_c = 0.664673
    condition_number: 14.858097268416847
    iterations: 6
    parameters:
      beta_F_at_jamming:
        value: 33.69728941391498
        standard_error: 5.3436534851572937
        n_points: 5
        dof: 3
        r_squared: 0.04144533552114904
        reduced_chi2: 30.631683551365853
        flag: ok
      beta_F_decay:
        value: 0.39130490446699751
        standard_error: 1.1381061810887054
        n_points: 5
        dof: 3
        r_squared: 0.04144533552114904
        reduced_chi2: 30.631683551365853
        flag: ok
  - calibration: free
    name: isotropic_fabric_scale
    equation: Eq. (Fveqn)
    data: "results/paper_table1/compress/w3/unloading.h5 (branch: unloading), 168 rows used, 29 left out (not jammed: P* <= 0, C* = 0 or phi_r = 1), 11 left out (not in equilibrium: E_kin/E_el > 0.01)"
    condition_number: 1
    iterations: 0
    parameters:
      g3:
        value: 1.2497332957025811
        standard_error: 0.00076357203652570381
        n_points: 168
        dof: 167
        r_squared: 0.99793240937166372
        reduced_chi2: 0.0036536017731130534
        flag: ok
  - calibration: free
    name: compression_branch
    equation: P* = p0 F_v/(g3 nu_c) x (1 - gamma_p x) (integral of Eq. (B)); C* = C0 + C1 (nu/nu_c - 1)^alpha; phi_r = phi_c exp(-phi_v (nu/nu_c - 1))
    data: "results/paper_table1/compress/w3/unloading.h5 (branch: unloading), 168 rows used, 29 left out (not jammed: P* <= 0, C* = 0 or phi_r = 1), 11 left out (not in equilibrium: E_kin/E_el > 0.01)"
    condition_number: 1363.040783420859
    iterations: 5
    parameters:
      p0:
        value: 0.041217704279303172
        standard_error: 3.0481546762688783e-05
        n_points: 504
        dof: 496
        r_squared: 0.99998891353052843
        reduced_chi2: 3.3655671121630735
        flag: ok
      gamma_p:
        value: -0.037285787249229541
        standard_error: 0.0044460304581225444
        n_points: 504
        dof: 496
        r_squared: 0.99998891353052843
        reduced_chi2: 3.3655671121630735
        flag: ok
      nu_c:
        value: 0.66467251172970532
        standard_error: 1.1529559342782773e-05
        n_points: 504
        dof: 496
        r_squared: 0.99998891353052843
        reduced_chi2: 3.3655671121630735
        flag: ok
      C0:
        value: 5.8540884047883148
        standard_error: 0.020951769733186982
        n_points: 504
        dof: 496
        r_squared: 0.99998891353052843
        reduced_chi2: 3.3655671121630735
        flag: ok
      C1:
        value: 8.2013104257322986
        standard_error: 0.034191102623266793
        n_points: 504
        dof: 496
        r_squared: 0.99998891353052843
        reduced_chi2: 3.3655671121630735
        flag: ok
      alpha:
        value: 0.54924890131544712
        standard_error: 0.0057274303378400662
        n_points: 504
        dof: 496
        r_squared: 0.99998891353052843
        reduced_chi2: 3.3655671121630735
        flag: ok
      phi_c:
        value: 0.14845124721040651
        standard_error: 0.0038122727886608304
        n_points: 504
        dof: 496
        r_squared: 0.99998891353052843
        reduced_chi2: 3.3655671121630735
        flag: ok
      phi_v:
        value: 17.127923459966187
        standard_error: 0.18830636116511862
        n_points: 504
        dof: 496
        r_squared: 0.99998891353052843
        reduced_chi2: 3.3655671121630735
        flag: ok
  - calibration: free
    name: bulk_modulus
    equation: Eq. (B)
    data: results/paper_table1/path/w3/nu0.691.h5, results/paper_table1/path/w3/nu0.706.h5, results/paper_table1/path/w3/nu0.75.h5, results/paper_table1/path/w3/nu0.781.h5, results/paper_table1/path/w3/nu0.812.h5 (40 rows)
    condition_number: 1212.4075137215582
    iterations: 4
    parameters:
      p0:
        value: 0.044468433186721883
        standard_error: 0.00098080069877087947
        n_points: 40
        dof: 37
        r_squared: 0.99856742979491109
        reduced_chi2: 2.0002972670835212e-05
        flag: ok
      gamma_p:
        value: 0.18258210953592491
        standard_error: 0.039149561639537263
        n_points: 40
        dof: 37
        r_squared: 0.99856742979491109
        reduced_chi2: 2.0002972670835212e-05
        flag: ok
      nu_c:
        value: 0.66799615531704859
        standard_error: 0.0028816057359832073
        n_points: 40
        dof: 37
        r_squared: 0.99856742979491109
        reduced_chi2: 2.0002972670835212e-05
        flag: ok
  - calibration: free
    name: first_anisotropy_modulus
    equation: Eq. (A_1) with F_dev = Fsgn sqrt(2 J2)
    data: results/paper_table1/path/w3/nu0.691.h5, results/paper_table1/path/w3/nu0.706.h5, results/paper_table1/path/w3/nu0.75.h5, results/paper_table1/path/w3/nu0.781.h5, results/paper_table1/path/w3/nu0.812.h5 (40 rows)
    condition_number: 1
    iterations: 0
    parameters:
      a_I:
        value: 0.9820343803881012
        standard_error: 0.031041245493467921
        n_points: 40
        dof: 39
        r_squared: 0.87669390110840639
        reduced_chi2: 3.2305940798440566e-05
        flag: ok
  - calibration: free
    name: second_anisotropy_modulus
    equation: Eq. (A_2) with F_dev = Fsgn sqrt(2 J2)
    data: results/paper_table1/path/w3/nu0.691.h5, results/paper_table1/path/w3/nu0.706.h5, results/paper_table1/path/w3/nu0.75.h5, results/paper_table1/path/w3/nu0.781.h5, results/paper_table1/path/w3/nu0.812.h5 (40 rows)
    condition_number: 1
    iterations: 0
    parameters:
      a_II:
        value: 1.115484917322261
        standard_error: 0.031971180481294888
        n_points: 40
        dof: 39
        r_squared: 0.88619753126045198
        reduced_chi2: 3.4270580445676606e-05
        flag: ok
  - calibration: free
    name: octahedral_shear_modulus
    equation: Eq. (G) with (G/B)_ini from Eq. (iso_GB)
    data: results/paper_table1/path/w3/nu0.691.h5, results/paper_table1/path/w3/nu0.706.h5, results/paper_table1/path/w3/nu0.75.h5, results/paper_table1/path/w3/nu0.781.h5, results/paper_table1/path/w3/nu0.812.h5 (40 rows)
    condition_number: 337.01755014635165
    iterations: 8
    parameters:
      ratio_max:
        value: 0.47696745704175031
        standard_error: 0.01233245235217653
        n_points: 40
        dof: 36
        r_squared: 0.89414616907803945
        reduced_chi2: 0.00042387640499234815
        flag: ok
      fabric_min:
        value: 4.6861076282775471
        standard_error: 0.27081446259228953
        n_points: 40
        dof: 36
        r_squared: 0.89414616907803945
        reduced_chi2: 0.00042387640499234815
        flag: ok
      fabric_scale:
        value: 1.2720485290031329
        standard_error: 0.27827843016743442
        n_points: 40
        dof: 36
        r_squared: 0.89414616907803945
        reduced_chi2: 0.00042387640499234815
        flag: ok
      g_I:
        value: 118.67327628230728
        standard_error: 19.098090951250168
        n_points: 40
        dof: 36
        r_squared: 0.89414616907803945
        reduced_chi2: 0.00042387640499234815
        flag: ok
  - calibration: free
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
    data: results/paper_table1/shear/w3/nu0.691/series.h5, 402 of 402 rows
    volume_fraction: 0.69099999999999984
    condition_number: 5.8243368890156813
    iterations: 20
    parameters:
      s_dev_max:
        value: 0.14921352434038582
        standard_error: 0.00092706205730229906
        n_points: 402
        dof: 399
        r_squared: 0.6720019392887957
        reduced_chi2: 0.00028557857327585917
        flag: ok
      s_dev_initial:
        value: -0.011896113562361085
        standard_error: 0.0072403917675274328
        n_points: 402
        dof: 399
        r_squared: 0.6720019392887957
        reduced_chi2: 0.00028557857327585917
        flag: ok
      beta_s:
        value: 65.819767617616733
        standard_error: 4.6590775677788798
        n_points: 402
        dof: 399
        r_squared: 0.6720019392887957
        reduced_chi2: 0.00028557857327585917
        flag: ok
  - calibration: free
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
    data: results/paper_table1/shear/w3/nu0.691/series.h5, 402 of 402 rows
    volume_fraction: 0.69099999999999984
    condition_number: 6.0852714530404777
    iterations: 19
    parameters:
      F_dev_max:
        value: 0.11101847909740876
        standard_error: 0.00067476753076543394
        n_points: 402
        dof: 399
        r_squared: 0.74918524259543462
        reduced_chi2: 0.00014649534444229653
        flag: ok
      F_dev_initial:
        value: -0.020760845371798137
        standard_error: 0.0049054010147616045
        n_points: 402
        dof: 399
        r_squared: 0.74918524259543462
        reduced_chi2: 0.00014649534444229653
        flag: ok
      beta_F:
        value: 57.131661360302338
        standard_error: 3.3493480068074213
        n_points: 402
        dof: 399
        r_squared: 0.74918524259543462
        reduced_chi2: 0.00014649534444229653
        flag: ok
  - calibration: free
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
    data: results/paper_table1/shear/w3/nu0.706/series.h5, 402 of 402 rows
    volume_fraction: 0.70599999999999996
    condition_number: 5.7240934015512366
    iterations: 6
    parameters:
      s_dev_max:
        value: 0.13913643551545041
        standard_error: 0.00055587667082532559
        n_points: 402
        dof: 399
        r_squared: 0.8519096140668041
        reduced_chi2: 0.00010155560759247495
        flag: ok
      s_dev_initial:
        value: -0.016611332699220927
        standard_error: 0.0041296249987826583
        n_points: 402
        dof: 399
        r_squared: 0.8519096140668041
        reduced_chi2: 0.00010155560759247495
        flag: ok
      beta_s:
        value: 62.619308298154287
        standard_error: 2.6508793958016015
        n_points: 402
        dof: 399
        r_squared: 0.8519096140668041
        reduced_chi2: 0.00010155560759247495
        flag: ok
  - calibration: free
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
    data: results/paper_table1/shear/w3/nu0.706/series.h5, 402 of 402 rows
    volume_fraction: 0.70599999999999996
    condition_number: 6.0284154798246883
    iterations: 14
    parameters:
      F_dev_max:
        value: 0.10373784139849584
        standard_error: 0.00045969568477847051
        n_points: 402
        dof: 399
        r_squared: 0.85078746076622813
        reduced_chi2: 6.6946360313234536e-05
        flag: ok
      F_dev_initial:
        value: -0.015113219203435497
        standard_error: 0.0031676790829237439
        n_points: 402
        dof: 399
        r_squared: 0.85078746076622813
        reduced_chi2: 6.6946360313234536e-05
        flag: ok
      beta_F:
        value: 53.845665217489078
        standard_error: 2.2894166253580832
        n_points: 402
        dof: 399
        r_squared: 0.85078746076622813
        reduced_chi2: 6.6946360313234536e-05
        flag: ok
  - calibration: free
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
    data: results/paper_table1/shear/w3/nu0.75/series.h5, 402 of 402 rows
    volume_fraction: 0.75000000000000044
    condition_number: 6.7398137088634904
    iterations: 8
    parameters:
      s_dev_max:
        value: 0.12328253302109907
        standard_error: 0.00049974853085732701
        n_points: 402
        dof: 399
        r_squared: 0.87146568674375802
        reduced_chi2: 7.703740183083651e-05
        flag: ok
      s_dev_initial:
        value: -0.01511861837300784
        standard_error: 0.0034794644733400293
        n_points: 402
        dof: 399
        r_squared: 0.87146568674375802
        reduced_chi2: 7.703740183083651e-05
        flag: ok
      beta_s:
        value: 48.901820338042313
        standard_error: 1.8989955978789905
        n_points: 402
        dof: 399
        r_squared: 0.87146568674375802
        reduced_chi2: 7.703740183083651e-05
        flag: ok
  - calibration: free
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
    data: results/paper_table1/shear/w3/nu0.75/series.h5, 402 of 402 rows
    volume_fraction: 0.75000000000000044
    condition_number: 6.943444019921043
    iterations: 6
    parameters:
      F_dev_max:
        value: 0.079904972978841179
        standard_error: 0.00030238551648960213
        n_points: 402
        dof: 399
        r_squared: 0.92461037302692894
        reduced_chi2: 2.7358412199194016e-05
        flag: ok
      F_dev_initial:
        value: -0.026848914841330687
        standard_error: 0.001989052447358136
        n_points: 402
        dof: 399
        r_squared: 0.92461037302692894
        reduced_chi2: 2.7358412199194016e-05
        flag: ok
      beta_F:
        value: 44.494932547226654
        standard_error: 1.2871931863459931
        n_points: 402
        dof: 399
        r_squared: 0.92461037302692894
        reduced_chi2: 2.7358412199194016e-05
        flag: ok
  - calibration: free
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
    data: results/paper_table1/shear/w3/nu0.781/series.h5, 402 of 402 rows
    volume_fraction: 0.78099999999999969
    condition_number: 6.8635261504497471
    iterations: 7
    parameters:
      s_dev_max:
        value: 0.11145398620724377
        standard_error: 0.00039239791745241049
        n_points: 402
        dof: 399
        r_squared: 0.89687871182281464
        reduced_chi2: 4.6786732493228489e-05
        flag: ok
      s_dev_initial:
        value: -0.008499876104696347
        standard_error: 0.0026618163352540186
        n_points: 402
        dof: 399
        r_squared: 0.89687871182281464
        reduced_chi2: 4.6786732493228489e-05
        flag: ok
      beta_s:
        value: 46.601013533484284
        standard_error: 1.5989076219126181
        n_points: 402
        dof: 399
        r_squared: 0.89687871182281464
        reduced_chi2: 4.6786732493228489e-05
        flag: ok
  - calibration: free
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
    data: results/paper_table1/shear/w3/nu0.781/series.h5, 402 of 402 rows
    volume_fraction: 0.78099999999999969
    condition_number: 7.4802042216142155
    iterations: 9
    parameters:
      F_dev_max:
        value: 0.060662685536706895
        standard_error: 0.00035190438053521439
        n_points: 402
        dof: 399
        r_squared: 0.88133150385285153
        reduced_chi2: 3.4272232265431551e-05
        flag: ok
      F_dev_initial:
        value: -0.025400208634946998
        standard_error: 0.0020440540715088613
        n_points: 402
        dof: 399
        r_squared: 0.88133150385285153
        reduced_chi2: 3.4272232265431551e-05
        flag: ok
      beta_F:
        value: 36.508520708184129
        standard_error: 1.3654145172585435
        n_points: 402
        dof: 399
        r_squared: 0.88133150385285153
        reduced_chi2: 3.4272232265431551e-05
        flag: ok
  - calibration: free
    name: stress_ratio_evolution
    equation: s_dev = s_dev^max - (s_dev^max - s_dev^0) exp(-beta_s eps_dev)
    data: results/paper_table1/shear/w3/nu0.812/series.h5, 402 of 402 rows
    volume_fraction: 0.81200000000000006
    condition_number: 7.4595796153671623
    iterations: 5
    parameters:
      s_dev_max:
        value: 0.10696481631003055
        standard_error: 0.00047752331191977754
        n_points: 402
        dof: 399
        r_squared: 0.88649240073951185
        reduced_chi2: 6.1355364985269124e-05
        flag: ok
      s_dev_initial:
        value: -0.0071452348560135217
        standard_error: 0.0026054113725735733
        n_points: 402
        dof: 399
        r_squared: 0.88649240073951185
        reduced_chi2: 6.1355364985269124e-05
        flag: ok
      beta_s:
        value: 34.416683389554009
        standard_error: 1.2601132877284991
        n_points: 402
        dof: 399
        r_squared: 0.88649240073951185
        reduced_chi2: 6.1355364985269124e-05
        flag: ok
  - calibration: free
    name: deviatoric_fabric_evolution
    equation: F_dev = F_dev^max - (F_dev^max - F_dev^0) exp(-beta_F eps_dev)
    data: results/paper_table1/shear/w3/nu0.812/series.h5, 402 of 402 rows
    volume_fraction: 0.81200000000000006
    condition_number: 8.6602409001193248
    iterations: 6
    parameters:
      F_dev_max:
        value: 0.045576366097766136
        standard_error: 0.00043377450709333005
        n_points: 402
        dof: 399
        r_squared: 0.85263450442980504
        reduced_chi2: 4.2819073669338036e-05
        flag: ok
      F_dev_initial:
        value: -0.028809107241988742
        standard_error: 0.0019374304170011306
        n_points: 402
        dof: 399
        r_squared: 0.85263450442980504
        reduced_chi2: 4.2819073669338036e-05
        flag: ok
      beta_F:
        value: 26.168971888308192
        standard_error: 1.1342505411286097
        n_points: 402
        dof: 399
        r_squared: 0.85263450442980504
        reduced_chi2: 4.2819073669338036e-05
        flag: ok
  - calibration: free
    name: s_dev_max_vs_volume_fraction
    equation: q = q_c exp(-b (nu/nu_c - 1))
    data: per-series fits above, nu_c = 0.667996
    condition_number: 11.843928486459536
    iterations: 4
    parameters:
      s_dev_max_at_jamming:
        value: 0.15684086160801561
        standard_error: 0.0027936733607302052
        n_points: 5
        dof: 3
        r_squared: 0.98294389869686738
        reduced_chi2: 7.3497156015110949e-06
        flag: ok
      s_dev_max_decay:
        value: 1.8963993281118989
        standard_error: 0.14617330107254184
        n_points: 5
        dof: 3
        r_squared: 0.98294389869686738
        reduced_chi2: 7.3497156015110949e-06
        flag: ok
  - calibration: free
    name: F_dev_max_vs_volume_fraction
    equation: q = q_c exp(-b (nu/nu_c - 1))
    data: per-series fits above, nu_c = 0.667996
    condition_number: 10.03173770158479
    iterations: 5
    parameters:
      F_dev_max_at_jamming:
        value: 0.13323098985797235
        standard_error: 0.0045546297180020425
        n_points: 5
        dof: 3
        r_squared: 0.98681170025650777
        reduced_chi2: 1.3559314606719506e-05
        flag: ok
      F_dev_max_decay:
        value: 4.6316842787375094
        standard_error: 0.34132215389587983
        n_points: 5
        dof: 3
        r_squared: 0.98681170025650777
        reduced_chi2: 1.3559314606719506e-05
        flag: ok
  - calibration: free
    name: beta_F_vs_volume_fraction
    equation: q = q_c exp(-b (nu/nu_c - 1))
    data: per-series fits above, nu_c = 0.667996
    condition_number: 10.384531229786235
    iterations: 5
    parameters:
      beta_F_at_jamming:
        value: 66.645715538183751
        standard_error: 3.1312866860889597
        n_points: 5
        dof: 3
        r_squared: 0.96653165704458366
        reduced_chi2: 7.1734456950886143
        flag: ok
      beta_F_decay:
        value: 3.8000873902551104
        standard_error: 0.44124810638839373
        n_points: 5
        dof: 3
        r_squared: 0.96653165704458366
        reduced_chi2: 7.1734456950886143
        flag: ok
notes:
  - "paper: g3 = 1.22 the paper's (section 4.3, w = 3), not fitted"
  - "paper: results/paper_table1/shear/w3/nu0.812/series.h5: F_dev over the rise eps_dev <= 0.1 does not determine its saturation (beta_F x window = 1.75734, flag ok); fitted over the whole series instead"
  - "ours: results/paper_table1/shear/w3/nu0.812/series.h5: F_dev over the rise eps_dev <= 0.1 does not determine its saturation (beta_F x window = 1.75734, flag ok); fitted over the whole series instead"
